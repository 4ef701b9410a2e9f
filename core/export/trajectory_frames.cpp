#include "core/export/trajectory_frames.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace cicerone::exporting {

std::optional<FrameChange> fitFrameChange(const std::vector<TrajectoryPose>& from, const std::vector<TrajectoryPose>& to) {
  constexpr double kSameTime = 1e-6;  // s
  constexpr double kMinSpread = 0.05;  // m: closer together, the rotation is not fixed
  auto byTime = [](const TrajectoryPose& p, const TrajectoryPose& q) { return p.timestamp < q.timestamp; };
  std::vector<TrajectoryPose> a = from, b = to;
  std::sort(a.begin(), a.end(), byTime);
  std::sort(b.begin(), b.end(), byTime);
  std::vector<Eigen::Vector2d> src, dst;
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (std::abs(a[i].timestamp - b[j].timestamp) <= kSameTime) {
      src.push_back(a[i++].pose.translation());
      dst.push_back(b[j++].pose.translation());
    } else if (a[i].timestamp < b[j].timestamp) {
      ++i;
    } else {
      ++j;
    }
  }
  if (src.size() < 3) return std::nullopt;
  Eigen::Matrix2Xd S(2, long(src.size())), D(2, long(dst.size()));
  for (size_t k = 0; k < src.size(); ++k) S.col(long(k)) = src[k], D.col(long(k)) = dst[k];
  const Eigen::Vector2d mean = S.rowwise().mean();
  if ((S.colwise() - mean).colwise().norm().maxCoeff() < kMinSpread) return std::nullopt;
  const Eigen::Matrix3d T = Eigen::umeyama(S, D, false);
  FrameChange out;
  out.T_to_from = geometry::Pose2(T(0, 2), T(1, 2), std::atan2(T(1, 0), T(0, 0)));
  out.poses = int(src.size());
  double sum = 0.0;
  for (size_t k = 0; k < src.size(); ++k) sum += (out.T_to_from * src[k] - dst[k]).squaredNorm();
  out.rms = std::sqrt(sum / double(src.size()));
  return out;
}

std::vector<TrajectoryPose> transformTrajectory(const std::vector<TrajectoryPose>& trajectory, const geometry::Pose2& T) {
  std::vector<TrajectoryPose> out;
  out.reserve(trajectory.size());
  for (const auto& p : trajectory) out.push_back({p.timestamp, T * p.pose});
  return out;
}

}  // namespace cicerone::exporting
