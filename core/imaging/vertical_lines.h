#pragma once

#include <vector>

#include "core/imaging/gray_image.h"

namespace cicerone::imaging {

/// Vertical edges of an image (paper §4.2: Sobel, then the Hough transform): candidates for
/// the room's corners, door and picture edges, on which the mosaic is placed.
struct VerticalLineOptions {
  double minGradient = 20.0;    // |d/dx| after Sobel (grey levels per px) for an edge pixel
  double maxTiltDegrees = 3.0;  // Hough segments farther than this from vertical are dropped
  double minLengthShare = 0.3;  // of the image height: shorter segments are dropped
  double maxGap = 10.0;         // px: Hough segments bridge gaps this long
  double mergeDistance = 3.0;   // px: segments this near in x are one line
};

struct VerticalLine {
  double x = 0.0;     // sub-pixel column at the segment's middle row
  double yTop = 0.0;  // rows it spans
  double yBottom = 0.0;
  double length = 0.0;    // px, summed over its merged Hough segments
  double contrast = 0.0;  // mean |d/dx| along it
};

/// The image's strong vertical lines, strongest (longest) first. Their columns are refined to
/// sub-pixel by a parabola through the horizontal gradient's peak on every row they span.
std::vector<VerticalLine> findVerticalLines(const GrayImage& image,
                                            const VerticalLineOptions& options = {});

}  // namespace cicerone::imaging
