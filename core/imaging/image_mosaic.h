#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace cicerone::imaging {

/// Homographies of consecutive pairs (pairH[i] maps image i to image i+1) chained into the
/// first image's frame: result[k] maps image k to image 0 (result[0] = identity).
std::vector<Eigen::Matrix3d> chainToFirst(const std::vector<Eigen::Matrix3d>& pairH);

struct MosaicOptions {
  int maxSide = 16000;  // px: a larger canvas means a degenerate chain, not a real mosaic
  int threads = 2;      // stripes of the canvas blended in parallel
};

struct MosaicSummary {
  int width = 0;
  int height = 0;
  Eigen::Vector2d originInFirst =
      Eigen::Vector2d::Zero();  // where the canvas's (0,0) lies in image 1
};

/// Warps the images (colour, read from `paths`) into the first image's frame and blends them
/// with feathering (weights falling to zero at each image's border); writes the mosaic to
/// `outPath` (format from its extension).
Result<MosaicSummary> writeMosaic(const std::vector<std::string>& paths,
                                  const std::vector<Eigen::Matrix3d>& pairH,
                                  const std::string& outPath, const MosaicOptions& options = {});

/// An 8-bit RGB image in memory, row-major, no padding (3 values per pixel).
struct RgbPixels {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// The same from images in memory (a robot's camera frames, no files in between).
Result<MosaicSummary> writeMosaicOf(const std::vector<RgbPixels>& images,
                                    const std::vector<Eigen::Matrix3d>& pairH,
                                    const std::string& outPath, const MosaicOptions& options = {});

}  // namespace cicerone::imaging
