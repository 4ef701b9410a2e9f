#pragma once

#include <string>

#include "core/common/result.h"
#include "core/imaging/gray_image.h"

namespace cicerone::imaging {

/// Reads any image OpenCV's imgcodecs can decode (PNG, JPEG, PGM, ...) as greyscale.
/// Fails with the file's name when it is missing or is not an image.
Result<GrayImage> readGrayImage(const std::string& path);

}  // namespace cicerone::imaging
