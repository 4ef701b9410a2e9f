#pragma once

#include <cstdint>
#include <vector>

namespace cicerone::imaging {

/// An 8-bit greyscale image, row-major, no padding: the plain type the registration API takes,
/// so that callers need no OpenCV header.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height values

  bool empty() const {
    return width <= 0 || height <= 0 || pixels.size() != std::size_t(width) * std::size_t(height);
  }
  std::uint8_t at(int x, int y) const {
    return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
};

}  // namespace cicerone::imaging
