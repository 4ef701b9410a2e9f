#pragma once
// Internal to core/texturing: how well a placement of a face's images agrees, measured from the
// images alone, so that each face can keep the best of the ways of placing them.

#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/texturing/face_texture.h"
#include "core/texturing/face_views.h"
#include "core/texturing/texture_plan.h"
#include "core/texturing/view_correction.h"

namespace cicerone::texturing {

/// The residual misregistration of `views` placed by `corrections`: each view against its
/// first, second and fourth neighbour along the face, the shift still left between them in
/// 25 cm tiles of their overlap (4 mm grid, NCC, sub-texel; a shift beyond the 3 cm search
/// counts as 3 cm), the features' disagreement with the placement (`feature_residuals`, m,
/// from mosaic_alignment.h's featureResiduals; empty when the images were not registered) and
/// the offset of the corner lines `corners` (found with the views so placed) from the plan's
/// ends; and the departure from the poses of the views' `offsets` (their content's motion at
/// each view's centre), and the score the choice minimises. Fills every field of the candidate
/// but its method.
PlacementCandidate measureMisregistration(const modeling::FloorPlan& plan, const WallFace& face,
                                          const std::vector<FaceView>& views,
                                          const std::vector<ViewCorrection>& corrections,
                                          const std::vector<Eigen::Vector2d>& offsets,
                                          const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                                          const std::vector<double>& feature_residuals,
                                          const std::vector<CornerLine>& corners);

}  // namespace cicerone::texturing
