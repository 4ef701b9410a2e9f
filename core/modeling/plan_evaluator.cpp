#include "core/modeling/plan_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <Eigen/Geometry>

namespace cicerone::modeling {
namespace {

Eigen::Vector2d unit(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return d.norm() > 1e-12 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

/// Whether p, on a wall running along `direction`, lies on one of `segments`: nearly parallel,
/// within match_distance across it, and between its ends (a wall does not recover what lies
/// beyond its end, however near).
bool explained(const Eigen::Vector2d& p, const Eigen::Vector2d& direction,
               const std::vector<geometry::Segment2>& segments, const EvaluationOptions& options) {
  const double cos_max = std::cos(options.match_angle);
  for (const auto& s : segments) {
    const Eigen::Vector2d u = unit(s.a, s.b);
    const double along = u.dot(p - s.a);
    if (along < 0 || along > s.length()) continue;
    if (std::abs(u.x() * (p.y() - s.a.y()) - u.y() * (p.x() - s.a.x())) > options.match_distance)
      continue;
    if (std::abs(u.dot(direction)) >= cos_max) return true;
  }
  return false;
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = std::clamp(q, 0.0, 1.0) * double(values.size() - 1);
  const auto i = std::size_t(std::floor(at));
  const std::size_t j = std::min(values.size() - 1, i + 1);
  return values[i] + (values[j] - values[i]) * (at - double(i));
}

FloorPlan transformPlan(const FloorPlan& plan, const geometry::Pose2& T) {
  FloorPlan out = plan;
  for (auto& w : out.walls) {
    w.a = T * w.a;
    w.b = T * w.b;
  }
  for (auto& c : out.corners) c.position = T * c.position;
  for (auto& o : out.openings) {
    o.a = T * o.a;
    o.b = T * o.b;
  }
  return out;
}

namespace {

/// Recovery of the true walls and spurious plan walls (the wall figures of PlanEvaluation).
void scoreWalls(const FloorPlan& plan, const std::vector<geometry::Segment2>& truth, const EvaluationOptions& options,
                const ObservedTest& observed, PlanEvaluation& e) {
  std::vector<geometry::Segment2> plan_segments;
  for (const auto& w : plan.walls) plan_segments.push_back({w.a, w.b});

  // Recovery of each true wall longer than the minimum.
  double total = 0.0, recovered = 0.0, total_seen = 0.0, recovered_seen = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double length = truth[i].length();
    if (length <= options.min_wall_length) continue;
    const Eigen::Vector2d u = unit(truth[i].a, truth[i].b);
    const int steps = std::max(1, int(std::round(length / options.step)));
    int hit = 0, seen = 0, seen_hit = 0;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = truth[i].a + u * (length * (k + 0.5) / steps);
      const bool ok = explained(p, u, plan_segments, options);
      hit += ok;
      if (observed && observed(p)) {
        ++seen;
        seen_hit += ok;
      }
    }
    PlanEvaluation::Recovery r{int(i), length, double(hit) / steps};
    if (observed) {
      r.observed_length = length * seen / steps;
      r.observed_fraction = seen > 0 ? double(seen_hit) / seen : 1.0;
      if (r.observed_length > options.min_wall_length) {
        e.worst_observed_recovery = std::min(e.worst_observed_recovery, r.observed_fraction);
        total_seen += r.observed_length;
        recovered_seen += r.observed_fraction * r.observed_length;
      }
    }
    e.recovery.push_back(r);
    e.worst_recovery = std::min(e.worst_recovery, r.fraction);
    total += length;
    recovered += r.fraction * length;
  }
  e.total_recovery = total > 0 ? recovered / total : 1.0;
  e.total_observed_recovery = total_seen > 0 ? recovered_seen / total_seen : 1.0;

  // Spurious stretches of plan walls.
  for (const auto& w : plan.walls) {
    const double length = w.length();
    const Eigen::Vector2d u = w.direction();
    const int steps = std::max(1, int(std::round(length / options.step)));
    double run = 0.0, longest = 0.0;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = w.a + u * (length * (k + 0.5) / steps);
      if (explained(p, u, truth, options)) {
        run = 0.0;
        continue;
      }
      run += length / steps;
      e.spurious_length += length / steps;
      longest = std::max(longest, run);
    }
    if (longest > options.min_wall_length) e.spurious_walls.push_back(w.id);
  }
}

}  // namespace

PlanEvaluation evaluatePlan(const FloorPlan& plan, const std::vector<geometry::Segment2>& truth,
                            const EvaluationOptions& options, const ObservedTest& observed) {
  PlanEvaluation e;

  // Vertices: every end of a true segment, once.
  std::vector<Eigen::Vector2d> vertices;
  for (const auto& s : truth)
    for (const auto& p : {s.a, s.b})
      if (std::none_of(vertices.begin(), vertices.end(),
                       [&](const Eigen::Vector2d& v) { return (v - p).norm() < 0.01; }))
        vertices.push_back(p);
  e.true_vertices = int(vertices.size());
  // For each true vertex, the nearest plan wall end within the radius.
  auto match = [&](const FloorPlan& p,
                   std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>* pairs) {
    std::vector<double> errors;
    for (const auto& v : vertices) {
      double best = options.vertex_radius;
      std::optional<Eigen::Vector2d> nearest;
      for (const auto& w : p.walls)
        for (const auto& q : {w.a, w.b})
          if ((q - v).norm() <= best) {
            best = (q - v).norm();
            nearest = q;
          }
      if (!nearest) continue;
      errors.push_back(best);
      if (pairs) pairs->emplace_back(*nearest, v);
    }
    return errors;
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs;
  e.vertex_errors = match(plan, &pairs);
  e.missed_vertices = e.true_vertices - int(e.vertex_errors.size());
  e.median_vertex_error = quantile(e.vertex_errors, 0.5);
  e.p95_vertex_error = quantile(e.vertex_errors, 0.95);
  if (pairs.size() >= 2) {
    // 2D Kabsch: the rotation and translation that fit the plan ends onto the true vertices.
    Eigen::Vector2d mp = Eigen::Vector2d::Zero(), mv = Eigen::Vector2d::Zero();
    for (const auto& [q, v] : pairs) {
      mp += q;
      mv += v;
    }
    mp /= double(pairs.size());
    mv /= double(pairs.size());
    double sxx = 0, sxy = 0, syx = 0, syy = 0;
    for (const auto& [q, v] : pairs) {
      const Eigen::Vector2d a = q - mp, b = v - mv;
      sxx += a.x() * b.x();
      sxy += a.x() * b.y();
      syx += a.y() * b.x();
      syy += a.y() * b.y();
    }
    const double theta = std::atan2(sxy - syx, sxx + syy);
    const Eigen::Vector2d t = mv - Eigen::Rotation2Dd(theta) * mp;
    e.best_alignment = geometry::Pose2(t.x(), t.y(), theta);
    const auto aligned = match(transformPlan(plan, e.best_alignment), nullptr);
    e.aligned_median_vertex_error = quantile(aligned, 0.5);
    e.aligned_p95_vertex_error = quantile(aligned, 0.95);
  }

  scoreWalls(plan, truth, options, observed, e);
  e.aligned_worst_recovery = e.worst_recovery;
  e.aligned_total_recovery = e.total_recovery;
  e.aligned_spurious_walls = e.spurious_walls.size();
  e.aligned_spurious_length = e.spurious_length;
  if (pairs.size() >= 2) {
    PlanEvaluation aligned;
    scoreWalls(transformPlan(plan, e.best_alignment), truth, options, observed, aligned);
    e.aligned_worst_recovery = aligned.worst_recovery;
    e.aligned_total_recovery = aligned.total_recovery;
    e.aligned_spurious_walls = aligned.spurious_walls.size();
    e.aligned_spurious_length = aligned.spurious_length;
  }
  return e;
}

std::string PlanEvaluation::toString() const {
  char text[1024];
  std::snprintf(
      text, sizeof text,
      "corners and ends: %zu of %d true vertices matched (%d missed), error median %.3f m, "
      "p95 %.3f m\n"
      "  after the best rigid fit (%.3f m, %.3f m, %.2f deg): median %.3f m, p95 %.3f m\n"
      "walls recovered: worst %.1f %%, all %.1f %% of the length of %zu true walls > 0.5 m\n"
      "  of the observed parts: worst %.1f %%, all %.1f %%\n"
      "spurious walls (> 0.5 m unexplained): %zu; unexplained length %.2f m\n"
      "  after the best rigid fit: walls recovered worst %.1f %%, all %.1f %%; spurious %zu, %.2f m\n",
      vertex_errors.size(), true_vertices, missed_vertices, median_vertex_error, p95_vertex_error,
      best_alignment.x(), best_alignment.y(), best_alignment.theta() * 180.0 / 3.141592653589793,
      aligned_median_vertex_error, aligned_p95_vertex_error, 100 * worst_recovery,
      100 * total_recovery, recovery.size(), 100 * worst_observed_recovery,
      100 * total_observed_recovery, spurious_walls.size(), spurious_length, 100 * aligned_worst_recovery,
      100 * aligned_total_recovery, aligned_spurious_walls, aligned_spurious_length);
  return text;
}

}  // namespace cicerone::modeling
