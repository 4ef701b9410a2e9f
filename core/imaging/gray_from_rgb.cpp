#include "core/imaging/gray_from_rgb.h"

namespace cicerone::imaging {

GrayImage grayFromRgb(const sensors::RgbImage& rgb) {
  GrayImage g{rgb.width, rgb.height, {}};
  g.pixels.resize(std::size_t(rgb.width) * std::size_t(rgb.height));
  for (std::size_t i = 0; i < g.pixels.size(); ++i) {
    const std::uint8_t* p = &rgb.pixels[3 * i];
    g.pixels[i] = std::uint8_t((299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000);
  }
  return g;
}

}  // namespace cicerone::imaging
