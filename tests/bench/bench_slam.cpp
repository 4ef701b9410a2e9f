// Offline 2D SLAM over a CARMEN log: writes the trajectory (for slam_eval.py) and the map, and
// prints scans, loop closures, wall time, real-time factor and peak memory.
//   bench_slam --log FILE [--out TRAJ] [--map PREFIX] [--threads N] [--max-scans N] [--relations FILE]
//              [--no-loop-closure] [--live] [--set key=value]...
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "core/io/carmen_reader.h"
#include "core/slam/map_writer.h"
#include "core/slam/offline_slam.h"
#include "core/slam/relations_metric.h"

using namespace cicerone;

int main(int argc, char** argv) {
  std::string log_path, traj_path, map_prefix, relations_path;
  long max_scans = -1;
  slam::SlamOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--log") log_path = next();
    else if (a == "--out") traj_path = next();
    else if (a == "--map") map_prefix = next();
    else if (a == "--relations") relations_path = next();
    else if (a == "--threads") options.threads = std::stoi(next());
    else if (a == "--max-scans") max_scans = std::stol(next());
    else if (a == "--no-loop-closure") options.loop_closure_enabled = false;
    else if (a == "--live") options.deterministic = false;
    else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || !slam::setOption(options, kv.substr(0, eq), kv.substr(eq + 1))) {
        std::cerr << "bad --set " << kv << '\n';
        return 2;
      }
    }
    else {
      std::cerr << "usage: bench_slam --log FILE [--out TRAJ] [--map PREFIX] [--threads N]"
                   " [--max-scans N] [--relations FILE] [--no-loop-closure] [--live] [--set key=value]...\n";
      return 2;
    }
  }
  if (log_path.empty()) {
    std::cerr << "--log FILE is required\n";
    return 2;
  }
  auto log = io::readCarmenLog(log_path);
  if (!log) {
    std::cerr << log.error().message << '\n';
    return 1;
  }
  if (max_scans >= 0) {
    long scans = 0;
    auto& m = log->messages;
    for (size_t i = 0; i < m.size(); ++i) {
      if (std::holds_alternative<sensors::LaserScan>(m[i]) && ++scans > max_scans) {
        m.resize(i);
        break;
      }
    }
  }
  const std::string settings = slam::toString(options);
  std::cout << "settings:\n" << settings;
  const auto result = slam::runOfflineSlam(log->messages, options);
  std::cout << result.report.toString();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory: %.1f MiB\n", double(usage.ru_maxrss) / 1024.0);
  // CPU time too: wall time on a shared machine says as much about the neighbours as about us.
  std::printf("cpu time: user %.1f s, system %.1f s (including reading the log)\n",
              double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec),
              double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec));
  if (!relations_path.empty()) {
    auto relations = slam::readRelations(relations_path);
    if (!relations) {
      std::cerr << relations.error().message << '\n';
      return 1;
    }
    const auto e = slam::evaluateRelations(result.trajectory, *relations);
    std::printf("relations: %zu used, %zu skipped; translation %.4f +/- %.4f m (max %.3f); "
                "rotation %.3f +/- %.3f deg (max %.2f)\n",
                e.used, e.skipped, e.translation_mean, e.translation_std, e.translation_max,
                e.rotation_mean, e.rotation_std, e.rotation_max);
  }
  if (!traj_path.empty()) {
    if (auto s = slam::writeTrajectory(result.trajectory, traj_path); !s) {
      std::cerr << s.error().message << '\n';
      return 1;
    }
    std::ofstream(traj_path + ".settings") << settings << result.report.toString();
  }
  if (!map_prefix.empty()) {
    if (auto s = slam::writeMapPgmYaml(result.map, map_prefix); !s) {
      std::cerr << s.error().message << '\n';
      return 1;
    }
    std::ofstream(map_prefix + ".settings") << settings << result.report.toString();
  }
  return 0;
}
