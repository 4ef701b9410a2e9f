#include "core/sim/texture.h"

#include <algorithm>
#include <cmath>

#include "core/sim/painting_art.h"
#include "core/sim/procedural_noise.h"

namespace cicerone::sim {
namespace {

constexpr double kSkirtingHeight = 0.12;  // m, a wooden skirting board under smooth walls
constexpr double kFrameWidth = 0.06;      // m, the gilt frame around each painting
constexpr double kShadow = 0.025;         // m, the frame's shadow on the wall

void put(sensors::RgbImage& img, int x, int y, unsigned c) {
  std::uint8_t* p = img.row(y) + 3 * x;
  p[0] = std::uint8_t(c >> 16);
  p[1] = std::uint8_t(c >> 8);
  p[2] = std::uint8_t(c);
}

unsigned get(const sensors::RgbImage& img, int x, int y) {
  const std::uint8_t* p = img.row(y) + 3 * x;
  return (unsigned(p[0]) << 16) | (unsigned(p[1]) << 8) | p[2];
}

/// Gilt frame: brighter on the outer rim and the top-left (light from above left), a dark rebate
/// next to the canvas.
unsigned frameColour(double du, double dv, double fw) {
  const double d = std::min(du, dv) / fw;  // 0 outer edge, 1 canvas
  double k = 0.75 + 0.35 * std::sin(d * 3.14159);
  if (d > 0.85) k = 0.45;
  return scaleRgb(0xb48c3c, k);
}

}  // namespace

sensors::RgbImage renderWallSegmentTexture(const World& world, const Wall& wall, int segment,
                                           double pixels_per_metre) {
  if (segment < 0 || segment + 1 >= int(wall.polyline.size()) || !(pixels_per_metre > 0.0)) {
    return {};
  }
  const Eigen::Vector2d a = wall.polyline[size_t(segment)], b = wall.polyline[size_t(segment) + 1];
  const double length = (b - a).norm();
  const int w = std::max(1, int(std::lround(length * pixels_per_metre)));
  const int h = std::max(1, int(std::lround(wall.height * pixels_per_metre)));
  sensors::RgbImage img(w, h);
  const double mx = length / w, my = wall.height / h;  // metres per pixel

  // The material continues across the polyline's corners: u is measured from its start.
  double u0 = 0.0;
  for (int s = 0; s < segment; ++s)
    u0 += (wall.polyline[size_t(s) + 1] - wall.polyline[size_t(s)]).norm();
  const bool smooth = wall.texture != "brick" && wall.texture != "stone" && wall.texture != "wood";
  for (int y = 0; y < h; ++y) {
    const double z = wall.height - (y + 0.5) * my;
    for (int x = 0; x < w; ++x) {
      const double u = u0 + (x + 0.5) * mx;
      unsigned c = sampleMaterial(wall.texture, u, z);
      if (smooth && z < kSkirtingHeight) c = z > kSkirtingHeight - 0.015 ? 0x4a3020 : 0x6a4428;
      put(img, x, y, c);
    }
  }

  for (const Painting& p : world.paintings) {
    if (p.wall_id != wall.id || p.segment != segment) continue;
    const PaintingArt art(p.style, p.seed);
    const double fw = std::min(kFrameWidth, 0.15 * std::min(p.width, p.height));
    const double top = p.bottom + p.height;
    const int x0 = std::max(0, int(std::floor(p.offset / mx)));
    const int x1 = std::min(w - 1, int(std::ceil((p.offset + p.width + kShadow) / mx)));
    const int y0 = std::max(0, int(std::floor((wall.height - top) / my)));
    const int y1 = std::min(h - 1, int(std::ceil((wall.height - p.bottom + kShadow) / my)));
    for (int y = y0; y <= y1; ++y) {
      const double z = wall.height - (y + 0.5) * my;
      for (int x = x0; x <= x1; ++x) {
        const double u = (x + 0.5) * mx - p.offset;  // from the painting's left edge
        const double dv = top - z;                   // from its top edge
        if (u < 0.0 || dv < 0.0) continue;
        if (u > p.width || dv > p.height) {
          // Soft shadow down and to the right of the frame.
          if (u < p.width + kShadow && dv < p.height + kShadow && u > kShadow && dv > kShadow) {
            put(img, x, y, scaleRgb(get(img, x, y), 0.7));
          }
          continue;
        }
        const double du_edge = std::min(u, p.width - u), dv_edge = std::min(dv, p.height - dv);
        if (du_edge < fw || dv_edge < fw) {
          put(img, x, y, frameColour(du_edge, dv_edge, fw));
        } else {
          put(img, x, y,
              art.sample((u - fw) / (p.width - 2 * fw), (dv - fw) / (p.height - 2 * fw)));
        }
      }
    }
  }
  return img;
}

}  // namespace cicerone::sim
