#pragma once

#include <QJsonObject>
#include <optional>
#include <string>

#include "core/pipeline/completion_status.h"
#include "core/sensors/ground_truth.h"
#include "core/sim/static_scene.h"
#include "core/sim/world.h"
#include "core/topology/session_evaluator.h"

namespace cicerone::cli {

/// What the map completion drive did, from the simulator's ground truth: time, distance driven,
/// clearances and collisions while the robot drove alone, and per R-node whether it was
/// revisited, how near to where the node was made it truly stood, and the views it took.
class CompletionReport {
 public:
  CompletionReport(const sim::World& world, double robot_radius);

  void add(const sensors::GroundTruth& truth);
  /// `status` is the engine's at the end; `evaluation` scores the nodes (their truth is the
  /// robot's true pose when they were revisited).
  QJsonObject toJson(const pipeline::CompletionStatus& status,
                     const topology::SessionEvaluation& evaluation) const;
  std::string summary(const pipeline::CompletionStatus& status,
                      const topology::SessionEvaluation& evaluation) const;

 private:
  sim::StaticScene scene_;
  double robot_radius_;
  double first_time_ = -1.0, last_time_ = 0.0;
  double path_ = 0.0;
  std::optional<Eigen::Vector2d> last_robot_;
  double min_obstacle_clearance_ = 1e9, min_people_clearance_ = 1e9;
  double obstacle_at_ = 0.0, people_at_ = 0.0;  ///< source times of the two minima
  int collisions_ = 0;
  bool in_collision_ = false;
};

}  // namespace cicerone::cli
