#pragma once
// Internal to core/texturing: per-image refinement of the camera poses on the wall plane. With
// SLAM-sized pose error (a few cm) the images of a face land a few cm apart; here each image's
// displacement on the face is measured against its overlapping neighbours (NCC, coarse to
// fine, sub-pixel, in tiles across each overlap at the fine level) and all of them solved
// jointly by least squares for each camera's correction along the wall, away from it and in
// yaw (view_correction.h), with a weak prior that keeps every image near where its pose puts
// it (which fixes the common position: the plan comes from the same map as the poses).

#include <Eigen/Core>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/texturing/face_views.h"
#include "core/texturing/texture_plan.h"
#include "core/texturing/placement_solve.h"

namespace cicerone::texturing {

/// Measures and solves the views' displacements on `face` (the views' own grid). `anchors`:
/// the corner lines found in the (unshifted) views, each saying where its image lies along the
/// wall relative to the plan's end (used when there are at least two; a wrong one is rejected
/// like any measurement that disagrees with the rest).
ViewAlignment alignViews(const modeling::FloorPlan& plan, const WallFace& face, const std::vector<FaceView>& views,
                         const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                         const std::vector<CornerLine>& anchors = {});

}  // namespace cicerone::texturing
