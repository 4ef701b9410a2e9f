#include <QCommandLineParser>
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/simulator_options_cli.h"
#include "core/pipeline/engine.h"
#include "drivers/simulator_source.h"

namespace cicerone::cli {

int runSimulate(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Runs the simulator headless through the engine.");
  parser.addHelpOption();
  app_cli::addSimulatorOptions(parser);
  parser.addOption({"duration", "Simulated seconds (default: 60).", "s", "60"});
  parser.process(args);
  auto options = app_cli::simulatorOptionsFrom(parser);
  auto speed = app_cli::speedFrom(parser, 0.0);
  bool ok = false;
  const double duration = parser.value("duration").toDouble(&ok);
  if (!options || !speed || !ok || duration <= 0) {
    std::fprintf(stderr, "simulate: %s\n",
                 !options ? options.error().message.c_str()
                 : !speed ? speed.error().message.c_str()
                          : "--duration: expected a positive number of seconds");
    return 2;
  }
  auto world = drivers::loadWorldByName(app_cli::worldFrom(parser).toStdString());
  if (!world) {
    std::fprintf(stderr, "simulate: %s\n", world.error().message.c_str());
    return 1;
  }
  pipeline::EngineOptions engine_options;
  engine_options.mapping_overflow = pipeline::OverflowPolicy::Block;
  pipeline::Engine engine(engine_options);
  drivers::SimulatorSource source(std::move(world.value()), options.value(), duration);
  engine.setCommandListener([&source](const sensors::VelocityCommand& c) { source.sendCommand(c); });
  engine.start();
  const auto t0 = std::chrono::steady_clock::now();
  source.setSpeed(*speed);
  source.start([&engine](sensors::Message&& m) { engine.push(std::move(m)); });
  source.waitUntilFinished();
  engine.flush();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto st = engine.stats();
  engine.stop();
  std::printf("world:            %s\n", source.world().name.c_str());
  std::printf("simulated time:   %.2f s\n", duration);
  for (const auto& t : st.topics)
    if (t.count) std::printf("%-17s %llu messages (%.1f Hz)\n", (t.name + ":").c_str(), t.count, t.rate_hz);
  std::printf("wall time:        %.3f s (%.1fx real time)\n", wall, wall > 0 ? duration / wall : 0.0);
  return 0;
}

}  // namespace cicerone::cli
