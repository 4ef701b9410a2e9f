#pragma once
// Internal to core/texturing: the part of a face an image covers, for the mosaic panel.

#include <vector>

#include "core/texturing/face_texture.h"
#include "core/texturing/face_views.h"

namespace cicerone::texturing {

/// The face's rectangle clipped to the view's frustum (in front of the camera and inside the
/// image): exact, since every bound is a half-plane of the texel grid under the homography.
std::vector<FacePoint> outlineOnFace(const FaceView& view, const WallFace& face);

}  // namespace cicerone::texturing
