#include <QCommandLineParser>
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/simulator_options_cli.h"
#include "core/pipeline/engine.h"
#include "drivers/log_playback_source.h"
#include "drivers/session_playback_source.h"

namespace cicerone::cli {

namespace {

/// A session's journal through the same engine, as a log is: what it counted, how fast.
int replaySession(const std::string& path, double speed) {
  const auto t0 = std::chrono::steady_clock::now();
  auto source = drivers::SessionPlaybackSource::open(path);
  if (!source) {
    std::fprintf(stderr, "replay: %s\n", source.error().message.c_str());
    return 1;
  }
  pipeline::EngineOptions options;
  options.mapping_overflow = pipeline::OverflowPolicy::Block;
  pipeline::Engine engine(options);
  engine.start();
  auto& src = **source;
  src.setSpeed(speed);
  src.start([&engine](sensors::Message&& m) { engine.push(std::move(m)); });
  src.waitUntilFinished();
  engine.flush();
  const auto stats = engine.stats();
  engine.stop();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& issue : src.issues()) std::fprintf(stderr, "%s\n", issue.c_str());
  std::printf("session:          %s\n", path.c_str());
  std::printf("laser scans:      %llu\n", stats.topics[0].count);
  std::printf("odometry:         %llu\n", stats.topics[1].count);
  std::printf("bad records:      %zu\n", src.issues().size());
  std::printf("rejected:         %llu\n", stats.invalid_messages);
  std::printf("session duration: %.3f s\n", src.duration());
  std::printf("wall time:        %.3f s (%.1fx real time)\n", wall, wall > 0 ? src.duration() / wall : 0.0);
  return src.issues().empty() ? 0 : 1;
}

}  // namespace

int runReplay(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Replays a CARMEN log through the playback driver and the "
                                   "engine; prints what it counted and how fast it went.");
  parser.addHelpOption();
  parser.addOption({"log", "The CARMEN log (.clf, .gz, .bz2).", "file"});
  parser.addOption({"session", "Or a session file (*.cicerone): its journal, read only.", "file"});
  parser.addOption({"speed", "Speed relative to real time, or 'max' (default).", "x"});
  parser.process(args);
  if (parser.isSet("log") == parser.isSet("session")) {
    std::fprintf(stderr, "replay: give either --log FILE or --session FILE\n");
    return 2;
  }
  auto speed = app_cli::speedFrom(parser, 0.0);
  if (!speed) {
    std::fprintf(stderr, "replay: %s\n", speed.error().message.c_str());
    return 2;
  }

  if (parser.isSet("session")) return replaySession(parser.value("session").toStdString(), *speed);
  const auto t0 = std::chrono::steady_clock::now();
  auto source = drivers::LogPlaybackSource::open(parser.value("log").toStdString());
  if (!source) {
    std::fprintf(stderr, "replay: %s\n", source.error().message.c_str());
    return 1;
  }
  for (const auto& issue : (*source)->issues()) std::fprintf(stderr, "%s\n", issue.toString().c_str());
  const auto t_read = std::chrono::steady_clock::now();

  pipeline::EngineOptions options;
  options.mapping_overflow = pipeline::OverflowPolicy::Block;  // a log loses nothing
  pipeline::Engine engine(options);
  engine.start();
  auto& src = **source;
  src.setSpeed(*speed);
  src.start([&engine](sensors::Message&& m) { engine.push(std::move(m)); });
  src.waitUntilFinished();
  engine.flush();
  const auto t1 = std::chrono::steady_clock::now();
  const auto stats = engine.stats();
  engine.stop();

  const double wall = std::chrono::duration<double>(t1 - t0).count();
  const double read = std::chrono::duration<double>(t_read - t0).count();
  const auto scans = stats.topics[0].count;
  std::printf("log:              %s\n", src.path().c_str());
  std::printf("laser scans:      %llu\n", scans);
  std::printf("odometry:         %llu\n", stats.topics[1].count);
  std::printf("malformed lines:  %zu\n", src.issues().size());
  std::printf("out of order:     %zu (delivered in timestamp order)\n", src.outOfOrderCount());
  std::printf("rejected:         %llu\n", stats.invalid_messages);
  std::printf("log duration:     %.3f s\n", src.duration());
  std::printf("wall time:        %.3f s (reading %.3f s)\n", wall, read);
  std::printf("processing rate:  %.0f scans/s, %.1fx real time\n", wall > 0 ? double(scans) / wall : 0.0,
              wall > 0 ? src.duration() / wall : 0.0);
  return 0;
}

}  // namespace cicerone::cli
