#include "core/texturing/frame_poses.h"

#include <algorithm>

#include "core/geometry/angle.h"

namespace cicerone::texturing {

std::optional<geometry::Pose2> poseAtTime(const std::vector<double>& stamps,
                                          const std::vector<geometry::Pose2>& poses, double t, double max_gap) {
  const size_t n = std::min(stamps.size(), poses.size());
  if (n == 0 || t < stamps.front() || t > stamps[n - 1]) return std::nullopt;
  const auto it = std::lower_bound(stamps.begin(), stamps.begin() + std::ptrdiff_t(n), t);
  const size_t hi = size_t(it - stamps.begin());
  if (stamps[hi] == t) return poses[hi];
  const size_t lo = hi - 1;
  const double dt = stamps[hi] - stamps[lo];
  if (dt > max_gap) return std::nullopt;
  const double f = (t - stamps[lo]) / dt;
  const auto& a = poses[lo];
  const auto& b = poses[hi];
  return geometry::Pose2(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()),
                         a.theta() + f * geometry::wrapAngle(b.theta() - a.theta()));
}

}  // namespace cicerone::texturing
