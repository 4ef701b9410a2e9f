#include "drivers/simulator_source.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <filesystem>
#include <utility>

namespace cicerone::drivers {
namespace {

class SimulatorProducer : public MessageProducer {
 public:
  SimulatorProducer(sim::World world, sim::SimulatorOptions options, double duration,
                    std::shared_ptr<SimulatorSource::CuratorVoice> voice)
      : sim_(std::move(world), std::move(options)), duration_(duration), voice_(std::move(voice)) {}

  bool produce(std::vector<sensors::Message>& out) override {
    if (duration_ > 0.0 && sim_.time() >= duration_) return false;
    sim_.step(out);
    if (auto said = sim_.takeCuratorCommands(); !said.empty()) {
      std::lock_guard lock(voice_->mutex);
      voice_->said.insert(voice_->said.end(), said.begin(), said.end());
      voice_->truth = sim_.groundTruth();
    }
    return true;
  }
  void applyCommand(const sensors::VelocityCommand& command) override { sim_.setCommand(command); }

 private:
  sim::Simulator sim_;
  double duration_;
  std::shared_ptr<SimulatorSource::CuratorVoice> voice_;
};

}  // namespace

SimulatorSource::SimulatorSource(sim::World world, sim::SimulatorOptions options, double duration)
    : SimulatorSource(std::move(world), std::move(options), duration, std::make_shared<CuratorVoice>()) {}

SimulatorSource::SimulatorSource(sim::World world, sim::SimulatorOptions options, double duration,
                                 std::shared_ptr<CuratorVoice> voice)
    : PacedSource("simulator: " + world.name,
                  std::make_unique<SimulatorProducer>(world, options, duration, voice)),
      world_(std::move(world)),
      options_(std::move(options)),
      voice_(std::move(voice)) {}

std::vector<sim::CuratorCommand> SimulatorSource::takeCuratorCommands(sensors::GroundTruth* truth) {
  std::lock_guard lock(voice_->mutex);
  if (truth) *truth = voice_->truth;
  return std::exchange(voice_->said, {});
}

std::vector<std::string> builtinWorldNames() {
  std::vector<std::string> names;
  for (const QString& f : QDir(QStringLiteral(":/worlds")).entryList({"*.json"}, QDir::Files))
    names.push_back(QFileInfo(f).completeBaseName().toStdString());
  return names;
}

Result<sim::World> loadWorldByName(const std::string& name_or_path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name_or_path, ec)) return sim::loadWorld(name_or_path);
  QFile f(QStringLiteral(":/worlds/%1.json").arg(QString::fromStdString(name_or_path)));
  if (!f.open(QIODevice::ReadOnly)) {
    std::string known;
    for (const auto& n : builtinWorldNames()) known += (known.empty() ? "" : ", ") + n;
    return Error{"no world named '" + name_or_path + "' (built in: " + known +
                 "; or give a world file path)"};
  }
  const QByteArray text = f.readAll();
  return sim::parseWorld(text.toStdString(), name_or_path + ".json");
}

}  // namespace cicerone::drivers
