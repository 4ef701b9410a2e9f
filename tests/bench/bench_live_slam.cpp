// Live SLAM cost per scan, as the engine's mapping worker pays it: LiveSlam (results applied
// when ready, never waited for), timed around every addScan call, on a CARMEN log and on the
// museum simulator. Scans are fed as fast as they are matched unless --speed paces them, so
// the loop-closure and optimisation threads compete with matching for the two cores: a worst
// case for a live session, which gets one scan every 0.1-0.2 s.
//   bench_live_slam [--log FILE] [--max-scans N] [--museum-drives N] [--speed X]
//                   [--set key=value]...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "core/io/carmen_reader.h"
#include "core/sim/simulator.h"
#include "core/slam/live_slam.h"

using namespace cicerone;
using Clock = std::chrono::steady_clock;

namespace {

struct Timing {
  std::vector<double> ms;  ///< per scan, wall time of LiveSlam::addScan
  double engine_mean_ms = 0.0;  ///< what the engine itself reports (matching + graph insertion)
  std::size_t nodes = 0, loop_closures = 0, optimizations = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

void print(const std::string& name, const Timing& t) {
  double sum = 0.0;
  for (double x : t.ms) sum += x;
  const double mean = t.ms.empty() ? 0.0 : sum / double(t.ms.size());
  std::printf("%-28s scans %6zu  mean %.2f ms  median %.2f ms  p99 %.2f ms  max %.1f ms  "
              "(engine's own figure %.2f ms; nodes %zu, loop closures %zu, optimisations %zu)\n",
              name.c_str(), t.ms.size(), mean, percentile(t.ms, 0.5), percentile(t.ms, 0.99),
              percentile(t.ms, 1.0), t.engine_mean_ms, t.nodes, t.loop_closures, t.optimizations);
}

/// Feeds the scans to a LiveSlam, pacing them at `speed` times their own clock (0: no pacing).
Timing run(const std::vector<sensors::LaserScan>& scans, const slam::SlamOptions& options,
           double speed) {
  Timing t;
  t.ms.reserve(scans.size());
  slam::LiveSlam slam(options);
  const auto start = Clock::now();
  for (const auto& scan : scans) {
    if (speed > 0.0) {
      const double due = (scan.timestamp - scans.front().timestamp) / speed;
      std::this_thread::sleep_until(start + std::chrono::duration<double>(due));
    }
    const auto t0 = Clock::now();
    slam.addScan(scan);
    t.ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    slam.poll();  // as the engine's mapping thread does after each scan
  }
  slam.publishPending();
  const auto view = slam.view();
  t.engine_mean_ms = view->mean_match_ms;
  t.nodes = view->trajectory.size();
  t.loop_closures = view->loop_closures.size();
  t.optimizations = view->graph.optimizations;
  return t;
}

std::vector<sensors::LaserScan> logScans(const std::string& path, long max_scans) {
  std::vector<sensors::LaserScan> scans;
  auto log = io::readCarmenLog(path);
  if (!log) {
    std::cerr << log.error().message << '\n';
    std::exit(1);
  }
  for (auto& m : log->messages) {
    if (auto* s = std::get_if<sensors::LaserScan>(&m)) scans.push_back(std::move(*s));
    if (max_scans >= 0 && long(scans.size()) >= max_scans) break;
  }
  return scans;
}

/// The museum corridor driven out and back `drives` times (as in the e2e test), with visitors.
std::vector<sensors::LaserScan> museumScans(int drives) {
  auto world = sim::loadWorld(CICERONE_SOURCE_DIR "/resources/worlds/museum.json");
  if (!world) {
    std::cerr << world.error().message << '\n';
    std::exit(1);
  }
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  options.seed = 3;
  sim::Simulator simulator(*world, options);
  struct Leg {
    double seconds, linear, angular;
  };
  std::vector<Leg> legs{{1.0, 0.0, 0.0}};
  for (int i = 0; i < drives; ++i) {
    legs.push_back({24.0, 0.4, 0.0});
    legs.push_back({4.5, 0.0, 0.7});
  }
  std::vector<sensors::LaserScan> scans;
  std::vector<sensors::Message> out;
  double t_end = 0.0;
  for (const auto& leg : legs) {
    t_end += leg.seconds;
    simulator.setCommand({simulator.time(), leg.linear, leg.angular});
    while (simulator.time() < t_end) {
      out.clear();
      simulator.step(out);
      for (auto& m : out)
        if (auto* s = std::get_if<sensors::LaserScan>(&m)) scans.push_back(std::move(*s));
    }
  }
  return scans;
}

}  // namespace

int main(int argc, char** argv) {
  std::string log_path = CICERONE_DATASETS_DIR "/intel/intel.clf";
  long max_scans = -1;
  int drives = 8;
  double speed = 0.0;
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
    else if (a == "--max-scans") max_scans = std::stol(next());
    else if (a == "--museum-drives") drives = std::stoi(next());
    else if (a == "--speed") speed = std::stod(next());
    else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      if (eq == std::string::npos ||
          !slam::setOption(options, kv.substr(0, eq), kv.substr(eq + 1))) {
        std::cerr << "bad --set " << kv << '\n';
        return 2;
      }
    } else {
      std::cerr << "usage: bench_live_slam [--log FILE] [--max-scans N] [--museum-drives N]"
                   " [--speed X] [--set key=value]...\n";
      return 2;
    }
  }
  if (speed > 0.0) std::printf("live SLAM, scans paced at %gx their own clock\n", speed);
  else std::printf("live SLAM, scans fed as fast as they are matched\n");
  if (drives > 0) print("museum simulator", run(museumScans(drives), options, speed));
  if (!log_path.empty()) {
    const std::string name = log_path.substr(log_path.rfind('/') + 1);
    print(name, run(logScans(log_path, max_scans), options, speed));
  }
  return 0;
}
