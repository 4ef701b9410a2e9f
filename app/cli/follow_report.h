#pragma once

#include <QJsonObject>
#include <optional>
#include <vector>

#include "core/people/follow_state.h"
#include "core/people/people_frame.h"
#include "core/people/tracking_evaluator.h"
#include "core/sensors/ground_truth.h"
#include "core/sensors/laser_scan.h"
#include "core/sim/static_scene.h"
#include "core/sim/world.h"

namespace cicerone::cli {

/// What a simulated guided tour with FOLLOW achieved, from the simulator's ground truth: time
/// the target was tracked, distance to the curator, clearances, collisions, stop times after a
/// loss, identity switches.
class FollowReport {
 public:
  FollowReport(const sim::World& world, double robot_radius, double curator_min = 1.0,
               double curator_max = 2.5);

  /// One ground-truth sample with what the engine believed at that time.
  void add(const sensors::GroundTruth& truth, const people::FollowStatus& status,
           const people::PeopleFrame* frame, const sensors::LaserScan* scan);
  QJsonObject toJson(double wall_seconds, bool tour_finished) const;
  /// One line per number, for the terminal.
  std::string summary() const;

 private:
  sim::StaticScene scene_;
  double robot_radius_;
  double curator_min_, curator_max_;
  people::TrackingEvaluator evaluator_;
  double first_time_ = -1.0, last_time_ = 0.0;
  double acquired_time_ = -1.0;
  long samples_ = 0, samples_after_acquire_ = 0, tracked_ = 0, within_ = 0;
  double distance_sum_ = 0.0, distance_min_ = 1e9, distance_max_ = 0.0;
  std::vector<double> distances_;
  double min_obstacle_clearance_ = 1e9, min_people_clearance_ = 1e9;
  int collisions_ = 0;
  bool in_collision_ = false;
  /// Each collision as it began: when, where, how fast the robot was going (over the last
  /// sample), and the nearest person (id, distance from the robot's centre) or -1.
  struct Collision {
    double t;
    Eigen::Vector2d robot;
    double robot_speed;
    int person;
    double person_distance;
  };
  std::vector<Collision> collision_events_;
  double min_people_clearance_at_ = 0.0;
  double closest_people_apart_ = 1e9, closest_people_apart_at_ = 0.0;
  double last_sample_time_ = -1.0;
  int target_changes_ = 0, last_target_ = 0;
  long wrong_target_ = 0;
  people::FollowStatus last_status_;
  double robot_path_ = 0.0, curator_path_ = 0.0;
  std::optional<Eigen::Vector2d> last_robot_, last_curator_;
};

}  // namespace cicerone::cli
