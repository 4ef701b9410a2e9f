#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/sim/world.h"

namespace cicerone::sim {

/// A vertical prism standing in the museum: a circle or a convex polygon in the map frame,
/// extruded from z_min to z_max. Obstacles are made of several (a table is four legs and a top);
/// the lidar sees those that cut its scan plane, the camera sees them all.
struct Solid {
  enum class Shape { Circle, Polygon };
  Shape shape = Shape::Circle;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle centre
  double radius = 0.0;
  std::vector<Eigen::Vector2d> polygon;  ///< convex, either orientation
  double z_min = 0.0;
  double z_max = 1.0;
  std::string material = "stone";
  int obstacle = -1;  ///< index into World::obstacles

  bool cutsHeight(double z) const { return z_min <= z && z <= z_max; }
  double distanceTo(const Eigen::Vector2d& p) const;  ///< 0 inside
};

/// The solids that make up one obstacle (legs, tops, backs) at its pose.
std::vector<Solid> solidsOf(const Obstacle& obstacle, int index);
/// All obstacles' solids.
std::vector<Solid> solidsOf(const World& world);

}  // namespace cicerone::sim
