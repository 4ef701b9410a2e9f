#include "core/modeling/snapping.h"

#include <cmath>
#include <numbers>

#include "core/geometry/segment.h"

namespace cicerone::modeling {
namespace {

/// Ends closer than this to the fixed end count as meeting there.
constexpr double kMeets = 1e-3;

}  // namespace

SnapResult snapToCorner(const FloorPlan& plan, const Eigen::Vector2d& p, double radius,
                        int ignore_wall_id) {
  SnapResult best{p, SnapKind::None};
  double best_distance = radius;
  for (const auto& w : plan.walls) {
    if (w.id == ignore_wall_id) continue;
    for (const auto& q : {w.a, w.b})
      if (const double d = (q - p).norm(); d <= best_distance) {
        best_distance = d;
        best = {q, SnapKind::Corner};
      }
  }
  for (const auto& c : plan.corners)
    if (const double d = (c.position - p).norm(); d < best_distance) {
      best_distance = d;
      best = {c.position, SnapKind::Corner};
    }
  return best;
}

SnapResult snapEndpoint(const FloorPlan& plan, int wall_id, WallEnd end, const Eigen::Vector2d& p,
                        const SnapOptions& options) {
  const Wall* wall = plan.findWall(wall_id);
  if (!wall) return {p, SnapKind::None};
  if (auto c = snapToCorner(plan, p, options.corner_radius, wall_id); c.kind != SnapKind::None)
    return c;

  const Eigen::Vector2d fixed = wall->end(end == WallEnd::A ? WallEnd::B : WallEnd::A);
  const Eigen::Vector2d v = p - fixed;
  if (v.norm() < 1e-6) return {p, SnapKind::None};

  // The reference direction: a wall meeting the fixed end (L or T), else the longest other wall.
  const Wall* reference = nullptr;
  for (const auto& w : plan.walls)
    if (w.id != wall_id && geometry::Segment2{w.a, w.b}.distanceTo(fixed) < kMeets) {
      reference = &w;
      break;
    }
  if (!reference)
    for (const auto& w : plan.walls)
      if (w.id != wall_id && (!reference || w.length() > reference->length())) reference = &w;
  if (!reference || reference->length() < 1e-6) return {p, SnapKind::None};

  // The nearest multiple of 90 degrees to the reference, if close enough.
  const Eigen::Vector2d u = reference->direction();
  const double angle = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  const double quarter = std::numbers::pi / 2;
  const double nearest = quarter * std::round(angle / quarter);
  if (std::abs(angle - nearest) > options.angle_tolerance) return {p, SnapKind::None};
  const double c = std::cos(nearest), s = std::sin(nearest);
  const Eigen::Vector2d direction(c * u.x() - s * u.y(), s * u.x() + c * u.y());
  return {fixed + direction * direction.dot(v), SnapKind::RightAngle};
}

}  // namespace cicerone::modeling
