#pragma once

#include "core/imaging/gray_image.h"
#include "core/sensors/camera_frame.h"

namespace cicerone::imaging {

/// A camera image in grey levels (ITU-R BT.601 luma, rounded), for the detectors that work on
/// grey: vertical lines, Harris corners.
GrayImage grayFromRgb(const sensors::RgbImage& rgb);

}  // namespace cicerone::imaging
