#include <QCommandLineParser>
#include <QImage>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <variant>

#include "app/cli/commands.h"
#include "app/cli/input_messages.h"
#include "core/io/carmen_reader.h"
#include "core/slam/map_writer.h"
#include "core/slam/offline_slam.h"
#include "core/slam/slam_options.h"

namespace cicerone::cli {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "slam: %s\n", message.c_str());
  return 1;
}

}  // namespace

int runSlam(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs 2D laser SLAM over a CARMEN log: local scan matching on submaps, loop closure and "
      "pose-graph optimisation. Prints the settings used and what it did.");
  parser.addHelpOption();
  parser.addOption({"log", "The CARMEN log (.clf, .gz, .bz2).", "file"});
  parser.addOption({"session", "Or a session file (*.cicerone): SLAM over its journal.", "file"});
  parser.addOption({"out", "Trajectory: one 'timestamp x y theta' line per laser scan.", "traj"});
  parser.addOption({"map", "Writes PREFIX.pgm, PREFIX.yaml (ROS map_server) and PREFIX.png.",
                    "prefix"});
  parser.addOption({"threads", "Worker threads for loop closure and optimisation.", "n"});
  parser.addOption({"set", "Sets one option, as key=value (keys as printed); repeatable.",
                    "key=value"});
  parser.process(args);
  if (parser.isSet("log") == parser.isSet("session")) {
    std::fprintf(stderr, "slam: give either --log FILE or --session FILE\n");
    return 2;
  }
  slam::SlamOptions options;
  if (parser.isSet("threads")) {
    bool ok = false;
    options.threads = parser.value("threads").toInt(&ok);
    if (!ok || options.threads < 0) return fail("--threads: expected a whole number >= 0");
  }
  for (const QString& kv : parser.values("set")) {
    const int eq = kv.indexOf('=');
    if (eq <= 0 || !slam::setOption(options, kv.left(eq).trimmed().toStdString(),
                                    kv.mid(eq + 1).trimmed().toStdString()))
      return fail("--set: unknown option or bad value in '" + kv.toStdString() + "'");
  }

  const auto t0 = std::chrono::steady_clock::now();
  const bool from_session = parser.isSet("session");
  const std::string log_path = parser.value(from_session ? "session" : "log").toStdString();
  auto log = from_session ? readSessionMessages(log_path) : readLogMessages(log_path);
  if (!log) return fail(log.error().message);
  for (const auto& issue : log->issues) std::fprintf(stderr, "%s\n", issue.c_str());

  const std::string settings = slam::toString(options);
  std::printf("settings:\n%s", settings.c_str());
  const auto result = slam::runOfflineSlam(log->messages, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& r = result.report;
  std::printf("%s", r.toString().c_str());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("log:              %s\n", log_path.c_str());
  std::printf("laser scans:      %zu\n", r.scans);
  std::printf("malformed lines:  %zu\n", log->issues.size());
  std::printf("loop closures:    %zu\n", r.graph.loop_closures);
  std::printf("wall time:        %.2f s (reading included)\n", wall);
  std::printf("real-time factor: %.1fx (log %.1f s)\n", wall > 0 ? r.log_seconds / wall : 0.0,
              r.log_seconds);
  std::printf("peak memory:      %.0f MiB\n", double(usage.ru_maxrss) / 1024.0);

  const std::string saved = settings + r.toString();
  if (parser.isSet("out")) {
    const std::string path = parser.value("out").toStdString();
    if (auto s = slam::writeTrajectory(result.trajectory, path); !s) return fail(s.error().message);
    std::ofstream(path + ".settings") << saved;
  }
  if (parser.isSet("map")) {
    const std::string prefix = parser.value("map").toStdString();
    if (auto s = slam::writeMapPgmYaml(result.map, prefix); !s) return fail(s.error().message);
    // The PNG is the same picture as the PGM; Qt converts it without a second renderer.
    const QString pgm = QString::fromStdString(prefix + ".pgm");
    const QString png = QString::fromStdString(prefix + ".png");
    if (!QImage(pgm).save(png)) return fail("cannot write " + png.toStdString());
    std::ofstream(prefix + ".settings") << saved;
  }
  return 0;
}

}  // namespace cicerone::cli
