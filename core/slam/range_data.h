#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace cicerone::slam {

/// One scan as the mapper uses it: the sensor origin, the end points of beams that hit
/// something, and the end points of no-return beams cut at a clearing length ("misses").
/// All in one frame (the robot base for a node; the local map frame once placed).
struct RangeData {
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();
  std::vector<Eigen::Vector2f> returns;
  std::vector<Eigen::Vector2f> misses;
};

inline std::vector<Eigen::Vector2f> transformPoints(const geometry::Pose2& T,
                                                    const std::vector<Eigen::Vector2f>& points) {
  const float c = float(std::cos(T.theta())), s = float(std::sin(T.theta()));
  const float tx = float(T.x()), ty = float(T.y());
  std::vector<Eigen::Vector2f> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(c * p.x() - s * p.y() + tx, s * p.x() + c * p.y() + ty);
  return out;
}

inline RangeData transformRangeData(const geometry::Pose2& T, const RangeData& data) {
  RangeData out;
  out.origin = (T * data.origin.cast<double>()).cast<float>();
  out.returns = transformPoints(T, data.returns);
  out.misses = transformPoints(T, data.misses);
  return out;
}

}  // namespace cicerone::slam
