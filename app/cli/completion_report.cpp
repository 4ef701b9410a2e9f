#include "app/cli/completion_report.h"

#include <QJsonArray>
#include <algorithm>
#include <cstdio>

namespace cicerone::cli {
namespace {

struct RNodeFigures {
  int r_nodes = 0, revisited = 0, complete_views = 0;
  double return_mean = 0.0, return_max = 0.0;
  double error_mean = 0.0, error_max = 0.0;  ///< node estimate against the truth at the visit
};

RNodeFigures figuresOf(const topology::SessionEvaluation& evaluation) {
  RNodeFigures f;
  for (const auto& n : evaluation.nodes) {
    if (n.type != topology::NodeType::Robot) continue;
    ++f.r_nodes;
    if (!n.revisited) continue;
    ++f.revisited;
    if (n.views >= 8) ++f.complete_views;
    f.return_mean += n.return_error;
    f.return_max = std::max(f.return_max, n.return_error);
    f.error_mean += n.position_error;
    f.error_max = std::max(f.error_max, n.position_error);
  }
  if (f.revisited > 0) {
    f.return_mean /= f.revisited;
    f.error_mean /= f.revisited;
  }
  return f;
}

}  // namespace

CompletionReport::CompletionReport(const sim::World& world, double robot_radius)
    : scene_(world), robot_radius_(robot_radius) {}

void CompletionReport::add(const sensors::GroundTruth& truth) {
  if (first_time_ < 0.0) first_time_ = truth.timestamp;
  last_time_ = truth.timestamp;
  const Eigen::Vector2d robot = truth.robot.translation();
  if (last_robot_) path_ += (robot - *last_robot_).norm();
  last_robot_ = robot;
  if (truth.robot_in_collision && !in_collision_) ++collisions_;
  in_collision_ = truth.robot_in_collision;
  if (const double c = scene_.clearance(robot, robot_radius_ + 2.0, 1.3) - robot_radius_;
      c < min_obstacle_clearance_) {
    min_obstacle_clearance_ = c;
    obstacle_at_ = truth.timestamp;
  }
  for (const auto& p : truth.people)  // a person as a 0.2 m disc, as FOLLOW's report counts them
    if (const double c = (p.position - robot).norm() - robot_radius_ - 0.2;
        c < min_people_clearance_) {
      min_people_clearance_ = c;
      people_at_ = truth.timestamp;
    }
}

QJsonObject CompletionReport::toJson(const pipeline::CompletionStatus& status,
                                     const topology::SessionEvaluation& evaluation) const {
  const RNodeFigures f = figuresOf(evaluation);
  QJsonObject o;
  o["phase"] = pipeline::completionPhaseName(status.phase);
  o["message"] = QString::fromStdString(status.message);
  o["planned_stops"] = status.stops;
  o["visited"] = status.visited;
  o["skipped"] = status.skipped;
  o["planned_length"] = status.planned_length;
  o["duration"] = first_time_ < 0.0 ? 0.0 : last_time_ - first_time_;
  o["driven"] = path_;
  o["min_clearance_obstacles"] = min_obstacle_clearance_;
  o["min_clearance_people"] = min_people_clearance_;
  o["min_clearance_obstacles_at"] = obstacle_at_;
  o["min_clearance_people_at"] = people_at_;
  o["collisions"] = collisions_;
  o["r_nodes"] = f.r_nodes;
  o["r_nodes_revisited"] = f.revisited;
  o["r_nodes_with_8_views"] = f.complete_views;
  o["return_error_mean"] = f.return_mean;
  o["return_error_max"] = f.return_max;
  o["revisited_position_error_mean"] = f.error_mean;
  o["revisited_position_error_max"] = f.error_max;
  return o;
}

std::string CompletionReport::summary(const pipeline::CompletionStatus& status,
                                      const topology::SessionEvaluation& evaluation) const {
  const RNodeFigures f = figuresOf(evaluation);
  char text[768];
  std::snprintf(text, sizeof text,
                "completion:       %s (%s): %d of %d stops looked around at, %d skipped\n"
                "  drive:          %.1f s, %.1f m driven (%.1f m planned); clearance obstacles "
                "%.2f m (t %.1f s), people %.2f m (t %.1f s); collisions %d\n"
                "  R-nodes:        %d of %d revisited, %d with all 8 views; back within %.3f m "
                "(mean), %.3f m (max) of where they were made\n"
                "  node poses:     at the visit %.3f m (mean), %.3f m (max) from the truth\n",
                pipeline::completionPhaseName(status.phase), status.message.c_str(), status.visited,
                status.stops, status.skipped, first_time_ < 0.0 ? 0.0 : last_time_ - first_time_,
                path_, status.planned_length, min_obstacle_clearance_, obstacle_at_,
                min_people_clearance_, people_at_, collisions_, f.revisited, f.r_nodes,
                f.complete_views, f.return_mean, f.return_max, f.error_mean, f.error_max);
  return text;
}

}  // namespace cicerone::cli
