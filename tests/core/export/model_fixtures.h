#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "core/export/session_results.h"
#include "core/modeling/floor_plan.h"

namespace cicerone::exporting::fixtures {

inline modeling::Wall wall(int id, double x1, double y1, double x2, double y2) {
  modeling::Wall w;
  w.id = id;
  w.a = {x1, y1};
  w.b = {x2, y2};
  w.height = 2.5;
  w.support = 100;
  return w;
}

inline topology::Node node(topology::NodeType type, double x, double y, const std::string& label,
                           topology::NodeCategory category, const std::string& notes) {
  topology::Node n;
  n.type = type;
  n.label = label;
  n.category = category;
  n.notes = notes;
  n.pose = geometry::Pose2(x, y, 0.0);
  return n;
}

/// Distance from p to the segment ab.
inline double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// What the small room holds, as the tests count it.
inline constexpr int kWalls = 5;
inline constexpr int kTrajectoryPoints = 23;
inline constexpr double kWallHeight = 2.5;

/// A 4 m x 3 m room: four sides, the south one in two walls around a 1 m door (x 1.5 to 2.5);
/// walls 2.5 m high. U-nodes 1 "Entrance" (door) and 3 "Fresco of the Annunciation"
/// (exhibit), R-node 2 between them; a 23-point trajectory from the door to the fresco; an
/// occupancy map (5 cm cells) with the walls occupied, the room free, the outside unknown.
inline SessionResults smallRoom() {
  SessionResults r;
  r.title = "Sala degli Affreschi";
  r.plan.walls = {wall(1, 0, 0, 1.5, 0), wall(2, 2.5, 0, 4, 0), wall(3, 4, 0, 4, 3),
                  wall(4, 4, 3, 0, 3), wall(5, 0, 3, 0, 0)};
  modeling::deriveTopology(r.plan);
  using topology::NodeCategory;
  using topology::NodeType;
  r.topology.addNode(node(NodeType::User, 2.0, 0.5, "Entrance", NodeCategory::Door,
                          "Main door, from the cloister"));
  r.topology.addNode(node(NodeType::Robot, 2.0, 1.5, "", NodeCategory::Other, ""));
  r.topology.addNode(node(NodeType::User, 1.0, 2.5, "Fresco of the Annunciation",
                          NodeCategory::Exhibit, "Tempera & gold leaf, \"restored\" <1998>"));
  for (int k = 0; k <= 12; ++k) r.trajectory.push_back({0.1 * k, {2.0, 0.3 + 0.1 * k, 0.0}});
  for (int k = 1; k <= 10; ++k)
    r.trajectory.push_back({1.2 + 0.1 * k, {2.0 - 0.1 * k, 1.5 + 0.1 * k, 0.0}});

  auto map = std::make_shared<slam::CompositeImage>();
  map->resolution = 0.05;
  map->origin = {-0.25, -0.25};
  map->width = 90;
  map->height = 70;
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(map->width * map->height);
  for (int row = 0; row < map->height; ++row)
    for (int col = 0; col < map->width; ++col) {
      const Eigen::Vector2d p =
          map->origin + map->resolution * Eigen::Vector2d(col + 0.5, row + 0.5);
      double d = 1e9;
      for (const auto& w : r.plan.walls) d = std::min(d, segmentDistance(p, w.a, w.b));
      const bool inside = p.x() > 0 && p.x() < 4 && p.y() > 0 && p.y() < 3;
      (*pixels)[row * map->width + col] = d < 0.05 ? 0 : inside ? 254 : 255;
    }
  map->pixels = pixels;
  r.occupancy = map;
  return r;
}

/// A fresh folder for one test's files.
inline std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cicerone_export_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace cicerone::exporting::fixtures
