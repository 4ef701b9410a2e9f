#include "core/texturing/placement_solve.h"

#include <algorithm>
#include <cmath>

namespace cicerone::texturing {
namespace {

/// The pose's own error, next to the measurements: along and away from the wall (m), yaw (rad).
/// A live SLAM tour's error in the museum: 1.2 cm rms per axis, 0.1 deg rms in yaw
/// (tests/bench/data/museum_tour_live_slam_error.csv). Along the wall the prior is weak: a common
/// error there is what the corner lines measure. The images alone cannot tell a common move
/// away from the wall (a scale of the whole face) from moves along it, so that prior is tight,
/// which keeps the face's scale where the poses put it; yaw is seen only in the keystone.
const Eigen::Vector3d kPriorSigma(0.1, 0.01, 0.003);
constexpr double kAnchorSigma = 0.003;  // m: a corner line's place along the wall (bench: 1 mm median)

std::vector<CorrectionMeasurement> cornerAnchors(const WallFace& face, const std::vector<FaceView>& views,
                                                 const std::vector<FaceView>& moved,
                                                 const std::vector<ViewCorrection>& so_far,
                                                 const std::vector<CornerLine>& anchors) {
  std::vector<CorrectionMeasurement> out;
  if (anchors.size() < 2) return out;
  for (const auto& c : anchors)
    for (size_t k = 0; k < views.size(); ++k) {
      if (views[k].frame != c.frame) continue;
      const Eigen::Vector2d q(c.u, face.height - views[k].camera.centre.z());
      const Eigen::Vector2d done = contentMotion(views[k], face, so_far[k], q);
      CorrectionMeasurement m;
      m.b = int(k);
      m.Jb = contentMotionJacobian(moved[k], face, q + done);
      m.value = Eigen::Vector2d((c.end == 0 ? 0.0 : face.length) - c.u - done.x(), 0.0);
      m.sigma = kAnchorSigma;
      m.along_only = true;
      out.push_back(m);
    }
  return out;
}

}  // namespace

std::pair<std::vector<ViewCorrection>, std::vector<CorrectionMeasurement>> solvePlacement(
    std::vector<CorrectionMeasurement> measured, const WallFace& face, const std::vector<FaceView>& views,
    const std::vector<FaceView>& moved, const std::vector<ViewCorrection>& so_far,
    const std::vector<CornerLine>& anchors, double reject) {
  const auto anchored = cornerAnchors(face, views, moved, so_far, anchors);
  measured.insert(measured.end(), anchored.begin(), anchored.end());
  std::vector<Eigen::Vector3d> prior;
  for (const auto& c : so_far) prior.push_back(-c.vector());
  const int n = int(views.size());
  const auto increments = solveCorrections(n, measured, prior, kPriorSigma, reject);
  std::vector<ViewCorrection> total;
  for (int k = 0; k < n; ++k) total.push_back(ViewCorrection::of(so_far[size_t(k)].vector() + increments[size_t(k)]));
  return {total, measured};
}

void keepBelievable(std::vector<ViewCorrection>& corrections) {
  for (auto& c : corrections)
    if (!c.vector().allFinite() || std::abs(c.along) > kMaxShiftCorrection ||
        std::abs(c.normal) > kMaxShiftCorrection || std::abs(c.yaw) > kMaxYawCorrection)
      c = ViewCorrection{};
}

ViewAlignment summarisePlacement(const WallFace& face, const std::vector<FaceView>& views,
                                 const std::vector<ViewCorrection>& corrections,
                                 const std::vector<CorrectionMeasurement>& solved, int attempted_pairs) {
  const size_t n = views.size();
  ViewAlignment out;
  out.corrections = corrections;
  std::vector<bool> touched(n, false);
  std::vector<std::pair<int, int>> measured_pairs;
  for (const auto& m : solved) {
    if (!m.inlier) continue;
    if (m.a < 0) {
      ++out.anchors;
    } else {
      measured_pairs.emplace_back(m.a, m.b);
      touched[size_t(m.a)] = true;
    }
    touched[size_t(m.b)] = true;
  }
  std::sort(measured_pairs.begin(), measured_pairs.end());
  out.measured_pairs = int(std::unique(measured_pairs.begin(), measured_pairs.end()) - measured_pairs.begin());
  out.rejected_pairs = attempted_pairs - out.measured_pairs;
  out.moved_views = int(std::count(touched.begin(), touched.end(), true));
  for (size_t k = 0; k < n; ++k) {
    const FaceView& v = views[k];
    const Eigen::Vector2d centre(0.5 * (v.j0 + v.j1) * face.su, 0.5 * (v.i0 + v.i1) * face.sv);
    out.offsets.push_back(contentMotion(v, face, out.corrections[k], centre));
  }
  return out;
}

}  // namespace cicerone::texturing
