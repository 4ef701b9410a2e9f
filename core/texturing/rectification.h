#pragma once
// Internal to core/texturing: an image resampled onto its view's rectangle of a face's grid.

#include <opencv2/core.hpp>

#include "core/sensors/camera_frame.h"
#include "core/texturing/face_views.h"

namespace cicerone::texturing {

/// CV_8UC3: texel (j, i) of the view's rectangle (origin at j0, i0), black outside the image.
cv::Mat rectify(const FaceView& view, const sensors::RgbImage& image);

}  // namespace cicerone::texturing
