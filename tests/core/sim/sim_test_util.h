#pragma once

#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "core/sensors/message.h"
#include "core/sim/simulator.h"
#include "core/sim/world.h"

namespace cicerone::sim::testing {

inline std::string worldPath(const std::string& name) {
  return std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/" + name;
}

/// A straight wall from a to b.
inline Wall straightWall(const std::string& id, Eigen::Vector2d a, Eigen::Vector2d b,
                         double height = 3.0) {
  Wall w;
  w.id = id;
  w.polyline = {a, b};
  w.height = height;
  return w;
}

/// A world with the given walls, the robot at `robot`, the curator standing far behind it.
inline World handBuiltWorld(std::vector<Wall> walls, geometry::Pose2 robot = {},
                            Eigen::Vector2d curator = {-30.0, 0.0}) {
  World w;
  w.name = "hand-built";
  w.walls = std::move(walls);
  w.robot_start = robot;
  w.curator_start = curator;
  return w;
}

/// Options without randomness and without a camera, for exact expectations.
inline SimulatorOptions exactOptions() {
  SimulatorOptions o;
  o.lidar.range_noise_sigma = 0.0;
  o.lidar.dropout_probability = 0.0;
  o.sonar.range_noise_sigma = 0.0;
  o.odometry_error = {1.0, 1.0, 0.0};
  o.camera.enabled = false;
  o.visitors = false;
  return o;
}

inline std::vector<sensors::Message> runFor(Simulator& sim, double seconds) {
  std::vector<sensors::Message> out;
  const double end = sim.time() + seconds - 1e-9;
  while (sim.time() < end) sim.step(out);
  return out;
}

template <typename T>
std::vector<T> messagesOf(const std::vector<sensors::Message>& msgs) {
  std::vector<T> out;
  for (const auto& m : msgs) {
    if (const T* v = std::get_if<T>(&m)) out.push_back(*v);
  }
  return out;
}

inline void writePpm(const std::string& path, const sensors::RgbImage& img) {
  std::ofstream f(path, std::ios::binary);
  f << "P6\n" << img.width << " " << img.height << "\n255\n";
  f.write(reinterpret_cast<const char*>(img.pixels.data()), std::streamsize(img.pixels.size()));
}

}  // namespace cicerone::sim::testing
