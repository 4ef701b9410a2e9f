// bench_people: leg detection + people tracking per 361-beam scan, on scans of the simulated
// museum (curator, visitors, chairs, table, pillars): 2 x 120 s with the robot standing and
// 60 s turning on the spot in room A (every scan's heading is then refined by scan alignment).
// Run pinned to one core:  taskset -c 0 build/default/tests/bench/bench_people
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/people/people_tracker.h"
#include "core/sim/simulator.h"

using namespace cicerone;

int main() {
  auto world = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/museum.json");
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().message.c_str());
    return 1;
  }
  // Scans along a drive through the entrance hall and rooms, recorded first so that only the
  // people code is timed.
  sim::SimulatorOptions o;
  o.camera.enabled = false;
  std::vector<std::pair<sensors::LaserScan, geometry::Pose2>> scans;
  // The entrance hall with the curator leaving, room A facing its table and chairs, and room A
  // again while the robot turns.
  struct Scene {
    geometry::Pose2 start;
    double turn;     // rad/s
    double seconds;
  };
  for (const Scene scene : {Scene{{1.5, 7.5, 0.0}, 0.0, 120.0}, Scene{{6.5, 3.0, 3.14159}, 0.0, 120.0},
                            Scene{{6.5, 3.0, 0.0}, 0.5, 60.0}}) {
    auto w = world.value();
    w.robot_start = scene.start;
    sim::Simulator simulator(w, o);
    simulator.setCommand({0.0, 0.0, scene.turn});
    geometry::Pose2 odom;
    std::vector<sensors::Message> out;
    while (simulator.time() < scene.seconds) {
      out.clear();
      simulator.step(out);
      for (auto& m : out) {
        if (auto* od = std::get_if<sensors::Odometry>(&m)) odom = od->pose;
        if (auto* s = std::get_if<sensors::LaserScan>(&m)) scans.emplace_back(*s, odom);
      }
    }
  }
  std::vector<double> per_scan;
  std::size_t people = 0, candidates = 0;
  for (int round = 0; round < 5; ++round) {
    people::PeopleTracker tracker;
    for (const auto& [scan, pose] : scans) {
      const auto a = std::chrono::steady_clock::now();
      const auto& f = tracker.update(scan, pose);
      const auto b = std::chrono::steady_clock::now();
      per_scan.push_back(std::chrono::duration<double, std::milli>(b - a).count());
      people += f.people.size();
      candidates += f.candidates.size();
    }
  }
  std::sort(per_scan.begin(), per_scan.end());
  double sum = 0.0;
  for (double v : per_scan) sum += v;
  std::printf("scans:        %zu x 5 (%zu beams each)\n", scans.size(),
              scans.front().first.ranges.size());
  std::printf("candidates:   %.1f per scan, people %.2f per scan\n",
              double(candidates) / double(per_scan.size()),
              double(people) / double(per_scan.size()));
  std::printf("per scan:     mean %.4f ms, median %.4f ms, p99 %.4f ms, max %.4f ms\n",
              sum / double(per_scan.size()), per_scan[per_scan.size() / 2],
              per_scan[per_scan.size() * 99 / 100], per_scan.back());
  return 0;
}
