#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// What the simulator knows to be true at one instant: only simulated sources produce it. Used
/// for evaluation and for the "ground truth" layers, never by the mapping itself.
struct GroundTruth {
  struct Person {
    int id = 0;
    bool is_curator = false;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< map frame
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    Eigen::Vector2d left_leg = Eigen::Vector2d::Zero();
    Eigen::Vector2d right_leg = Eigen::Vector2d::Zero();
  };
  Timestamp timestamp = 0.0;
  geometry::Pose2 robot;  ///< T_map_base
  bool robot_in_collision = false;
  std::vector<Person> people;
};

}  // namespace cicerone::sensors
