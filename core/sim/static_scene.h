#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/sim/solid.h"
#include "core/sim/world.h"

namespace cicerone::sim {

/// One straight piece of a wall.
struct WallSegment {
  Eigen::Vector2d a, b;
  int wall = 0;     ///< index into World::walls
  int segment = 0;  ///< index of the polyline segment
  double height = 3.0;
};

/// Where a ray stopped. `u` is the distance from the wall segment's start (walls only).
struct RayHit {
  enum class Kind { None, Wall, Solid };
  Kind kind = Kind::None;
  double t = 0.0;
  int index = -1;  ///< wall segment or solid
  double u = 0.0;
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  ///< unit, facing the ray origin
};

/// The fixed part of the museum (walls and obstacles) in a uniform grid, for ray casting and
/// collision queries. A ray visits only the cells it crosses and stops at the first cell that
/// holds its nearest hit, so a scan costs about the same in a big museum as in a small one.
class StaticScene {
 public:
  explicit StaticScene(const World& world, double cell_size = 0.5);

  /// Nearest hit of origin + t * dir (dir unit length, t <= max_t) with walls and with the solids
  /// that cut height `z` (walls are seen at any height below their top).
  RayHit castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_t, double z,
                 bool with_solids = true) const;
  /// Distance from p to the nearest wall or solid starting below `z_top`, looked for up to
  /// `search_radius` (returns search_radius when nothing is nearer).
  double clearance(const Eigen::Vector2d& p, double search_radius, double z_top) const;

  const std::vector<WallSegment>& wallSegments() const { return walls_; }
  const std::vector<Solid>& solids() const { return solids_; }

 private:
  // Grid items: wall segments, solid polygon edges, solid circles.
  struct Edge {
    Eigen::Vector2d a, b;
    int solid;  ///< -1 for a wall segment
    int wall_segment;
  };
  void insert(int item, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
              std::vector<std::vector<int>>& cells) const;
  double itemDistance(int item, const Eigen::Vector2d& p, double z_top) const;

  std::vector<WallSegment> walls_;
  std::vector<Solid> solids_;
  std::vector<Edge> edges_;   ///< items [0, edges_.size())
  std::vector<int> circles_;  ///< items [edges_.size(), ...): solid index
  Eigen::Vector2d origin_;
  double cell_ = 0.5;
  int nx_ = 1, ny_ = 1;
  std::vector<int>
      cell_start_;  ///< CSR layout: items of cell c in cell_items_[start[c], start[c+1])
  std::vector<int> cell_items_;
};

}  // namespace cicerone::sim
