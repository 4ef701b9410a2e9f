#include "drivers/log_playback_source.h"

#include <filesystem>
#include <utility>
#include <variant>

namespace cicerone::drivers {
namespace {

/// Hands out the messages of a sorted log, one per call, so that pause and stop act between
/// any two messages.
class LogProducer : public MessageProducer {
 public:
  LogProducer(std::vector<sensors::Message> messages, std::size_t errors)
      : messages_(std::move(messages)), errors_(errors) {}

  bool produce(std::vector<sensors::Message>& out) override {
    if (next_ >= messages_.size()) {
      messages_ = {};  // played: give the memory back
      return false;
    }
    out.push_back(std::move(messages_[next_++]));
    return true;
  }
  unsigned long long errorCount() const override { return errors_; }

 private:
  std::vector<sensors::Message> messages_;
  std::size_t next_ = 0;
  std::size_t errors_;
};

}  // namespace

LogPlaybackSource::LogPlaybackSource(std::string name, std::unique_ptr<MessageProducer> producer)
    : PacedSource(std::move(name), std::move(producer)) {}

Result<std::unique_ptr<LogPlaybackSource>> LogPlaybackSource::open(const std::string& path) {
  auto log = io::readCarmenLog(path);
  if (!log.ok()) return log.error();

  std::size_t scans = 0, odometry = 0;
  for (const auto& m : log->messages) {
    if (std::holds_alternative<sensors::LaserScan>(m)) ++scans;
    if (std::holds_alternative<sensors::Odometry>(m)) ++odometry;
  }
  const std::size_t count = log->messages.size();
  const double first = count ? sensors::timestampOf(log->messages.front()) : 0.0;
  const double last = count ? sensors::timestampOf(log->messages.back()) : 0.0;

  auto producer =
      std::make_unique<LogProducer>(std::move(log->messages), log->issues.size());
  // make_unique cannot reach the private constructor.
  std::unique_ptr<LogPlaybackSource> source(new LogPlaybackSource(
      "log " + std::filesystem::path(path).filename().string(), std::move(producer)));
  source->path_ = path;
  source->issues_ = std::move(log->issues);
  source->duration_ = last - first;
  source->first_timestamp_ = first;
  source->scan_count_ = scans;
  source->odometry_count_ = odometry;
  source->message_count_ = count;
  source->out_of_order_ = log->out_of_order;
  return source;
}

}  // namespace cicerone::drivers
