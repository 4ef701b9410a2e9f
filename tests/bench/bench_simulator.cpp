// Real-time factor of the built-in simulator on the museum world (one thread, so one core):
// lidar + odometry headless, then with the side camera at 10 Hz. Run by hand:
//   build/default/tests/bench/bench_simulator [simulated_seconds]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include "core/sim/simulator.h"

using namespace cicerone;

namespace {

struct Row {
  std::string name;
  double simulated = 0.0;
  double wall = 0.0;
  size_t scans = 0, frames = 0, odometry = 0;
};

Row run(const std::string& name, const sim::World& world, sim::SimulatorOptions options,
        double seconds) {
  sim::Simulator simulator(world, options);
  std::vector<sensors::Message> out;
  Row row;
  row.name = name;
  const auto start = std::chrono::steady_clock::now();
  int k = 0;
  while (simulator.time() < seconds) {
    // A slow wandering drive; bumping into things just stops the base until the turn frees it.
    if (k++ % 200 == 0) {
      const double phase = 0.001 * k;
      simulator.setCommand({simulator.time(), 0.4, 0.5 * ((int(phase * 7) % 3) - 1)});
    }
    simulator.step(out);
    for (const auto& m : out) {
      row.scans += std::holds_alternative<sensors::LaserScan>(m);
      row.frames += std::holds_alternative<sensors::CameraFrame>(m);
      row.odometry += std::holds_alternative<sensors::Odometry>(m);
    }
    out.clear();
  }
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.simulated = simulator.time();
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 120.0;
  const std::string path = std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/museum.json";
  auto world = sim::loadWorld(path);
  if (!world.ok()) {
    std::fprintf(stderr, "%s\n", world.error().message.c_str());
    return 1;
  }
  sim::SimulatorOptions headless;
  headless.camera.enabled = false;
  sim::SimulatorOptions camera;
  camera.camera.enabled = true;
  camera.camera.rate_hz = 10.0;

  std::vector<Row> rows;
  rows.push_back(run("lidar 10 Hz + odometry", world.value(), headless, seconds));
  rows.push_back(run("lidar + odometry + camera 10 Hz", world.value(), camera, seconds));

  std::printf("Simulator real-time factor, world %s, %.0f s simulated, one thread\n",
              world->name.c_str(), seconds);
  std::printf("%-34s %10s %10s %8s %8s %12s %10s\n", "configuration", "sim [s]", "wall [s]",
              "scans", "frames", "real-time x", "required");
  const double required[] = {200.0, 10.0};
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double factor = r.simulated / r.wall;
    std::printf("%-34s %10.1f %10.3f %8zu %8zu %12.1f %9.0fx %s\n", r.name.c_str(), r.simulated,
                r.wall, r.scans, r.frames, factor, required[i],
                factor >= required[i] ? "ok" : "SLOW");
  }
  return 0;
}
