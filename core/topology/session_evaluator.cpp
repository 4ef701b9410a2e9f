#include "core/topology/session_evaluator.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace cicerone::topology {

SessionEvaluator::SessionEvaluator(const geometry::Pose2& T_world_map, RNodeOptions rules,
                                   double turn_reach, double marginal)
    : T_world_map_(T_world_map), rules_(rules), turn_reach_(turn_reach), marginal_(marginal) {}

void SessionEvaluator::add(const sensors::GroundTruth& truth) {
  if (!samples_.empty() && truth.timestamp <= samples_.back().t) return;
  Sample s{truth.timestamp, truth.robot, std::nullopt, 0.0};
  for (const auto& p : truth.people)
    if (p.is_curator) s.curator = p.position;
  if (!samples_.empty())
    s.path = samples_.back().path + samples_.back().robot.distanceTo(truth.robot);
  samples_.push_back(s);
}

std::size_t SessionEvaluator::indexAt(double t) const {
  // The last sample at or before t.
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                             [](double v, const Sample& s) { return v < s.t; });
  return it == samples_.begin() ? 0 : std::size_t(it - samples_.begin()) - 1;
}

std::optional<geometry::Pose2> SessionEvaluator::robotAt(double t) const {
  if (samples_.empty() || t < samples_.front().t - 1e-6 || t > samples_.back().t + 0.2)
    return std::nullopt;
  const std::size_t i = indexAt(t);
  if (i + 1 >= samples_.size()) return samples_[i].robot;
  const Sample &a = samples_[i], &b = samples_[i + 1];
  const double f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  const double theta = a.robot.theta() + f * geometry::angleDiff(b.robot.theta(), a.robot.theta());
  const Eigen::Vector2d p = (1.0 - f) * a.robot.translation() + f * b.robot.translation();
  return geometry::Pose2(p.x(), p.y(), theta);
}

std::optional<Eigen::Vector2d> SessionEvaluator::curatorAt(double t) const {
  if (samples_.empty() || t < samples_.front().t - 1e-6 || t > samples_.back().t + 0.2)
    return std::nullopt;
  const std::size_t i = indexAt(t);
  if (i + 1 >= samples_.size() || !samples_[i + 1].curator) return samples_[i].curator;
  if (!samples_[i].curator) return samples_[i + 1].curator;
  const double f = std::clamp((t - samples_[i].t) / (samples_[i + 1].t - samples_[i].t), 0.0, 1.0);
  return Eigen::Vector2d((1.0 - f) * *samples_[i].curator + f * *samples_[i + 1].curator);
}

double SessionEvaluator::pathAt(double t) const {
  if (samples_.empty()) return 0.0;
  const std::size_t i = indexAt(t);
  if (i + 1 >= samples_.size()) return samples_[i].path;
  const double f = std::clamp((t - samples_[i].t) / (samples_[i + 1].t - samples_[i].t), 0.0, 1.0);
  return samples_[i].path + f * (samples_[i + 1].path - samples_[i].path);
}

double SessionEvaluator::turnAt(double t) const {
  // The robot's heading summed step by step over ±window of path: a turn in place counts, and a
  // full turn is not folded back to zero.
  const std::size_t i = indexAt(t);
  const double here = samples_[i].path;
  std::size_t lo = i, hi = i;
  while (lo > 0 && here - samples_[lo - 1].path <= rules_.turn_window) --lo;
  while (hi + 1 < samples_.size() && samples_[hi + 1].path - here <= rules_.turn_window) ++hi;
  double turned = 0.0;
  for (std::size_t k = lo; k < hi; ++k)
    turned += geometry::angleDiff(samples_[k + 1].robot.theta(), samples_[k].robot.theta());
  return std::abs(turned);
}

SessionEvaluation SessionEvaluator::evaluate(const HybridMap& map) const {
  SessionEvaluation ev;
  if (samples_.empty()) return ev;
  std::vector<const Node*> nodes;
  for (const Node& n : map.nodes()) nodes.push_back(&n);
  std::sort(nodes.begin(), nodes.end(), [](const Node* a, const Node* b) { return a->created < b->created; });

  double u_sum = 0.0, r_sum = 0.0;
  for (const Node* n : nodes) {
    const auto robot = robotAt(n->revisited.value_or(n->created));
    if (!robot) continue;
    NodeResult r;
    r.id = n->id;
    r.type = n->type;
    r.label = n->label;
    r.created = n->created;
    r.revisited = n->revisited;
    if (n->revisited)
      if (const auto made = robotAt(n->created)) r.return_error = made->distanceTo(*robot);
    if (n->views) {
      r.views = int(n->views->views.size());
      r.images = n->views->images();
    }
    r.estimate = T_world_map_ * n->pose;
    r.at_curator = n->offset.translation().norm() > 1e-9;
    r.truth = *robot;
    if (r.at_curator) {
      const auto curator = curatorAt(n->created);
      if (!curator) continue;
      r.truth = geometry::Pose2(curator->x(), curator->y(), robot->theta());
    }
    r.position_error = r.estimate.distanceTo(r.truth);
    r.heading_error = std::abs(geometry::angleDiff(r.estimate.theta(), r.truth.theta()));
    r.turned = turnAt(n->created);
    r.turn = r.turned > rules_.turn_angle;
    if (n->type == NodeType::User) {
      ++ev.u_nodes;
      u_sum += r.position_error;
      ev.u_max_error = std::max(ev.u_max_error, r.position_error);
    } else {
      ++ev.r_nodes;
      r_sum += r.position_error;
      ev.r_max_error = std::max(ev.r_max_error, r.position_error);
    }
    ev.nodes.push_back(r);
  }
  if (ev.u_nodes) ev.u_mean_error = u_sum / ev.u_nodes;
  if (ev.r_nodes) ev.r_mean_error = r_sum / ev.r_nodes;

  // Spacing between consecutive nodes along the robot's true path. A node is "fixed" (the
  // division cannot move it) when it is a U-node or stands at a turn.
  auto fixed = [&](std::size_t k) {
    return ev.nodes[k].type == NodeType::User || ev.nodes[k].turn;
  };
  for (std::size_t k = 0; k + 1 < ev.nodes.size(); ++k) {
    Spacing s;
    s.from = ev.nodes[k].id;
    s.to = ev.nodes[k + 1].id;
    s.length = pathAt(ev.nodes[k + 1].created) - pathAt(ev.nodes[k].created);
    s.within = s.length >= rules_.min_spacing - 1e-9 && s.length <= rules_.max_spacing + 1e-9;
    if (!s.within) {
      // The whole stretch between the fixed nodes around this one decides what was possible.
      std::size_t a = k, b = k + 1;
      while (a > 0 && !fixed(a)) --a;
      while (b + 1 < ev.nodes.size() && !fixed(b)) ++b;
      const double stretch = pathAt(ev.nodes[b].created) - pathAt(ev.nodes[a].created);
      const int parts = partsFor(stretch, rules_);
      const double part = stretch / parts;
      if (stretch < rules_.min_spacing) s.excuse = "stretch between fixed nodes shorter than 2 m";
      else if (std::abs(part - s.length) < 0.35 && (part < rules_.min_spacing || part > rules_.max_spacing))
        s.excuse = "no division of this stretch fits 2-3 m";
      else if ((ev.nodes[k].turn || ev.nodes[k + 1].turn) && s.length < rules_.min_spacing)
        s.excuse = "next to a turn node";
      if (s.excuse.empty()) ++ev.spacing_violations;
    }
    ev.spacings.push_back(s);
  }

  // Sharp turns of the true path (away from the first and last node: the rules place nodes
  // between U-nodes only), and whether a node stands at each.
  if (!nodes.empty()) {
    const double t_first = nodes.front()->created, t_last = nodes.back()->created;
    std::size_t i = 0;
    while (i < samples_.size()) {
      if (samples_[i].t <= t_first || samples_[i].t >= t_last || turnAt(samples_[i].t) <= rules_.turn_angle) {
        ++i;
        continue;
      }
      std::size_t peak = i, end = i;
      double peak_turn = turnAt(samples_[i].t);
      while (end + 1 < samples_.size() && samples_[end + 1].t < t_last &&
             turnAt(samples_[end + 1].t) > rules_.turn_angle) {
        ++end;
        if (const double a = turnAt(samples_[end].t); a > peak_turn + 1e-9) {
          peak_turn = a;
          peak = end;
        }
      }
      TurnCheck c;
      c.time = samples_[peak].t;
      c.position = samples_[peak].robot.translation();
      c.angle = peak_turn;
      // A node in the turning stretch, or within reach of its ends along the path, stands at
      // it (the robot judges turns on its odometry and dumps every 0.3 m).
      for (const NodeResult& r : ev.nodes) {
        const double s = pathAt(r.created);
        if (s >= samples_[i].path - turn_reach_ && s <= samples_[end].path + turn_reach_) {
          c.node = r.id;
          break;
        }
      }
      c.marginal = peak_turn < rules_.turn_angle + marginal_;
      if (!c.node) ++(c.marginal ? ev.marginal_turns_missed : ev.turns_missed);
      ev.turns.push_back(c);
      i = end + 1;
    }
  }
  return ev;
}

}  // namespace cicerone::topology
