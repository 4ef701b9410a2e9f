#include "core/geometry/segment.h"

#include <algorithm>
#include <cmath>

namespace cicerone::geometry {

Eigen::Vector2d Segment2::closestPoint(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
  return a + t * d;
}

double Segment2::distanceTo(const Eigen::Vector2d& p) const { return (p - closestPoint(p)).norm(); }

std::optional<double> intersectRaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                          const Segment2& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = dir.x() * e.y() - dir.y() * e.x();
  if (std::abs(denom) < 1e-15) return std::nullopt;  // parallel: a grazing ray sees nothing
  const Eigen::Vector2d w = s.a - origin;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> intersectRayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                         const Eigen::Vector2d& center, double radius) {
  const Eigen::Vector2d m = origin - center;
  const double a = dir.squaredNorm();
  const double b = m.dot(dir);
  const double c = m.squaredNorm() - radius * radius;
  const double disc = b * b - a * c;
  if (disc < 0.0 || a <= 0.0) return std::nullopt;
  const double sq = std::sqrt(disc);
  double t = (-b - sq) / a;
  if (t < 0.0) t = (-b + sq) / a;  // origin inside the circle
  if (t < 0.0) return std::nullopt;
  return t;
}

}  // namespace cicerone::geometry
