#pragma once
// Internal to core/texturing: what the two ways of placing a face's images on it (the
// refinement of view_alignment.h and the feature mosaic of mosaic_alignment.h) share: the
// corner lines as anchors, the pose priors, the solve and what it reports.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/texturing/correction_solver.h"
#include "core/texturing/face_texture.h"
#include "core/texturing/face_views.h"
#include "core/texturing/view_correction.h"

namespace cicerone::texturing {

/// One way of placing a face's images: per view, the correction of its camera (correctView puts
/// it in place), and how far that moves its content at the centre of what it sees, in metres
/// (x along the grid's columns, a -> b; y along its rows, downwards): minus the displacement its
/// pose gave it.
struct ViewAlignment {
  std::vector<ViewCorrection> corrections;
  std::vector<Eigen::Vector2d> offsets;
  int measured_pairs = 0;  ///< overlapping pairs with a measurement kept in the final solve
  int rejected_pairs = 0;  ///< measured, then rejected as inconsistent with the others
  int moved_views = 0;     ///< views with at least one kept measurement
  int anchors = 0;         ///< corner-line anchors kept in the final solve
};

/// The largest pose error believed along and away from the wall (m) and in yaw (rad): beyond,
/// a camera keeps its pose.
constexpr double kMaxShiftCorrection = 0.12;
constexpr double kMaxYawCorrection = 0.02;

/// Solves for increments on top of `so_far` (the corrections found before; `moved` the views
/// corrected by them, where the Jacobians are taken) from `measured` and, when there are at
/// least two, the corner lines `anchors` (found in the unmoved `views`: each says where its
/// view's content must go along the wall). The pose prior holds the total near zero. Returns
/// the total corrections and the measurements with their inlier flags (the anchors last).
std::pair<std::vector<ViewCorrection>, std::vector<CorrectionMeasurement>> solvePlacement(
    std::vector<CorrectionMeasurement> measured, const WallFace& face, const std::vector<FaceView>& views,
    const std::vector<FaceView>& moved, const std::vector<ViewCorrection>& so_far,
    const std::vector<CornerLine>& anchors, double reject);

/// A camera the solve moved beyond any pose error SLAM leaves (or not finitely: a view seen
/// edge-on) keeps its pose.
void keepBelievable(std::vector<ViewCorrection>& corrections);

/// The final solve's report: the corrections, their offsets at each view's centre, and the
/// counts of kept pairs and anchors (`attempted_pairs`: the pairs measured before rejection).
ViewAlignment summarisePlacement(const WallFace& face, const std::vector<FaceView>& views,
                                 const std::vector<ViewCorrection>& corrections,
                                 const std::vector<CorrectionMeasurement>& solved, int attempted_pairs);

}  // namespace cicerone::texturing
