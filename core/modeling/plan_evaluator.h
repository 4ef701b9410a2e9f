#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"
#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

struct EvaluationOptions {
  double match_distance = 0.10;  ///< m: a plan wall recovers a true wall within this distance
  double match_angle = 0.175;    ///< rad (10 degrees): and this direction
  double min_wall_length = 0.5;  ///< m: shorter true walls and spurious parts are not scored
  double vertex_radius = 0.5;    ///< m: a true corner or end farther from every plan end is missed
  double step = 0.01;            ///< m between samples along walls
};

/// How a plan compares with the true walls (issue #6's targets).
struct PlanEvaluation {
  /// Per true vertex (wall end or corner, duplicates merged) with a plan wall end within
  /// vertex_radius: the distance to the nearest plan wall end.
  std::vector<double> vertex_errors;
  int true_vertices = 0;
  int missed_vertices = 0;
  double median_vertex_error = 0.0;
  double p95_vertex_error = 0.0;
  /// The same after the rigid motion that best fits the matched ends onto the truth (least
  /// squares): what is left is the plan's own error and the map's bending, not where SLAM put
  /// the map frame as a whole.
  geometry::Pose2 best_alignment;
  double aligned_median_vertex_error = 0.0;
  double aligned_p95_vertex_error = 0.0;
  /// Per true wall segment longer than min_wall_length: the fraction of its length within
  /// match_distance and match_angle of a plan wall.
  struct Recovery {
    int segment = 0;  ///< index in the truth
    double length = 0.0;
    double fraction = 0.0;
    double observed_length = 0.0;    ///< the part the sensor saw (with an `observed` test)
    double observed_fraction = 1.0;  ///< recovered share of that part
  };
  std::vector<Recovery> recovery;
  double worst_recovery = 1.0;
  double total_recovery = 1.0;  ///< recovered length / total length
  /// The same over the parts of the true walls that were observed, for walls with more than
  /// min_wall_length observed (only with an `observed` test).
  double worst_observed_recovery = 1.0;
  double total_observed_recovery = 1.0;
  /// Plan walls with a stretch longer than min_wall_length that no true wall explains.
  std::vector<int> spurious_walls;
  double spurious_length = 0.0;  ///< m, all unexplained plan wall length
  /// The wall figures again with the plan moved by best_alignment.
  double aligned_worst_recovery = 1.0;
  double aligned_total_recovery = 1.0;
  std::size_t aligned_spurious_walls = 0;
  double aligned_spurious_length = 0.0;

  std::string toString() const;
};

/// Whether the sensor saw the true wall at a point (e.g. the map has an occupied cell there): a
/// wall that was never in view cannot be recovered, and the observed figures leave it out.
using ObservedTest = std::function<bool(const Eigen::Vector2d&)>;

/// Scores `plan` against `truth`; both in the same frame (see transformPlan).
PlanEvaluation evaluatePlan(const FloorPlan& plan, const std::vector<geometry::Segment2>& truth,
                            const EvaluationOptions& options = {},
                            const ObservedTest& observed = {});

/// The plan with every point mapped through T (e.g. T_world_map, the robot's start pose in the
/// simulator's world: the SLAM map frame starts there).
FloorPlan transformPlan(const FloorPlan& plan, const geometry::Pose2& T);

/// The q-quantile (0..1) of values, linearly interpolated; 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace cicerone::modeling
