#pragma once

#include <Eigen/Core>
#include <optional>

namespace cicerone::geometry {

/// A line segment from a to b in the plane.
struct Segment2 {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();

  double length() const { return (b - a).norm(); }
  /// Distance from p to the closest point of the segment.
  double distanceTo(const Eigen::Vector2d& p) const;
  Eigen::Vector2d closestPoint(const Eigen::Vector2d& p) const;
};

/// Intersection of the ray origin + t*dir (t >= 0) with a segment; returns t if they meet.
/// `dir` need not be unit length: t is in units of |dir|.
std::optional<double> intersectRaySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                          const Segment2& s);

/// Intersection of the ray with a circle; returns the smallest t >= 0 if they meet.
std::optional<double> intersectRayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                         const Eigen::Vector2d& center, double radius);

}  // namespace cicerone::geometry
