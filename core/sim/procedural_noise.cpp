#include "core/sim/procedural_noise.h"

#include <cmath>

namespace cicerone::sim {

double hash2(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  std::uint64_t h = std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^
                    std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
                    (std::uint64_t(seed) + 0x165667B19E3779F9ull);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return double(h >> 11) * 0x1.0p-53;
}

double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0 - 2.0 * tx);
  ty = ty * ty * (3.0 - 2.0 * ty);
  const double a = hash2(ix, iy, seed), b = hash2(ix + 1, iy, seed);
  const double c = hash2(ix, iy + 1, seed), d = hash2(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

double fractalNoise(double x, double y, int octaves, std::uint32_t seed) {
  double sum = 0.0, amp = 0.5, norm = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * valueNoise(x, y, seed + std::uint32_t(o) * 101u);
    norm += amp;
    x *= 2.03;
    y *= 2.03;
    amp *= 0.5;
  }
  return norm > 0.0 ? sum / norm : 0.0;
}

unsigned mixRgb(unsigned a, unsigned b, double t) {
  return packRgb(red(a) + (red(b) - red(a)) * t, green(a) + (green(b) - green(a)) * t,
                 blue(a) + (blue(b) - blue(a)) * t);
}

unsigned scaleRgb(unsigned c, double k) { return packRgb(red(c) * k, green(c) * k, blue(c) * k); }

}  // namespace cicerone::sim
