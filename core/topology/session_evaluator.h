#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/sensors/ground_truth.h"
#include "core/topology/hybrid_map.h"
#include "core/topology/r_node_planner.h"

namespace cicerone::topology {

/// One node of a guided session against the simulator's truth, both in the world frame.
struct NodeResult {
  int id = 0;
  NodeType type = NodeType::Robot;
  std::string label;
  double created = 0.0;
  bool at_curator = false;  ///< CREATE-A-NODE-HERE: the truth is her position, not the robot's
  geometry::Pose2 estimate;
  geometry::Pose2 truth;
  double position_error = 0.0;
  double heading_error = 0.0;  ///< rad, absolute
  bool turn = false;           ///< the true path turns by more than the rule's angle here
  double turned = 0.0;         ///< rad the true path turns here (over the rule's window)
  int views = 0, images = 0;   ///< the look-around's stops and images at this node
  /// Map completion came back to it (source time); the truth is the robot's pose then.
  std::optional<double> revisited;
  /// How far from where the node was made the robot truly stood when it came back (m).
  double return_error = 0.0;
};

/// A stretch of path between two consecutive nodes (robot's true path length between them).
struct Spacing {
  int from = 0, to = 0;
  double length = 0.0;
  bool within = false;  ///< in [min_spacing, max_spacing]
  /// Why a stretch outside the band is allowed by the rules, empty if it is not:
  /// "next to a turn node", "stretch between fixed nodes shorter than 2 m", "3-4 m stretch".
  std::string excuse;
};

/// A sharp turn of the true path and whether a node stands at it.
struct TurnCheck {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double angle = 0.0;  ///< rad, over the rule's window
  int node = 0;        ///< the node within `turn_reach` of it along the path, 0: none
  /// Within `marginal` of the rule's angle: the robot judges turns on its odometry, whose
  /// heading differs from the truth by about that much, so a miss here is not held against it.
  bool marginal = false;
};

struct SessionEvaluation {
  std::vector<NodeResult> nodes;
  std::vector<Spacing> spacings;
  std::vector<TurnCheck> turns;
  double u_mean_error = 0.0, u_max_error = 0.0;
  double r_mean_error = 0.0, r_max_error = 0.0;
  int u_nodes = 0, r_nodes = 0;
  int spacing_violations = 0;  ///< outside 2-3 m with no excuse from the rules
  int turns_missed = 0;           ///< clear turns (beyond the marginal band) without a node
  int marginal_turns_missed = 0;
};

/// Judges a guided session against the simulator's ground truth. Independent of how the nodes
/// were made: the truth path's length and turns are measured here from the true trajectory,
/// not taken from the planner.
class SessionEvaluator {
 public:
  /// `T_world_map`: where the map frame lies in the world (the robot's start pose, which SLAM
  /// takes as its origin; known, not fitted to the result).
  /// `turn_reach`: a node this far along the path from a turning stretch stands at it (the
  /// rule judges turns over ±1 m of path). `marginal`: rad either side of the rule's angle.
  explicit SessionEvaluator(const geometry::Pose2& T_world_map, RNodeOptions rules = {},
                            double turn_reach = 1.0, double marginal = 0.035);

  /// One ground-truth sample (in time order).
  void add(const sensors::GroundTruth& truth);

  SessionEvaluation evaluate(const HybridMap& map) const;

  /// The robot's true pose at time t (interpolated), nullopt outside the samples.
  std::optional<geometry::Pose2> robotAt(double t) const;
  std::optional<Eigen::Vector2d> curatorAt(double t) const;

 private:
  struct Sample {
    double t;
    geometry::Pose2 robot;
    std::optional<Eigen::Vector2d> curator;
    double path;  ///< robot's true path length since the first sample
  };
  double pathAt(double t) const;
  /// Heading change of the true path over ±window of path around time t (rad).
  double turnAt(double t) const;
  std::size_t indexAt(double t) const;

  geometry::Pose2 T_world_map_;
  RNodeOptions rules_;
  double turn_reach_;
  double marginal_;
  std::vector<Sample> samples_;
};

}  // namespace cicerone::topology
