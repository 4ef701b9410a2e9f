#pragma once

#include <cstdint>

namespace cicerone::sim {

/// Lattice hash in [0, 1): the same integers and seed always give the same value.
double hash2(std::int64_t x, std::int64_t y, std::uint32_t seed);
/// Smooth value noise in [0, 1), one lattice cell per unit.
double valueNoise(double x, double y, std::uint32_t seed);
/// Fractal sum of value noise (octaves halve in amplitude and double in frequency), in [0, 1).
double fractalNoise(double x, double y, int octaves, std::uint32_t seed);

/// Packed 0xRRGGBB helpers.
inline unsigned packRgb(double r, double g, double b) {
  auto c = [](double v) { return unsigned(v <= 0.0 ? 0.0 : v >= 255.0 ? 255.0 : v + 0.5); };
  return (c(r) << 16) | (c(g) << 8) | c(b);
}
inline double red(unsigned c) { return double((c >> 16) & 0xff); }
inline double green(unsigned c) { return double((c >> 8) & 0xff); }
inline double blue(unsigned c) { return double(c & 0xff); }
/// a + (b - a) * t per channel.
unsigned mixRgb(unsigned a, unsigned b, double t);
/// Each channel times k.
unsigned scaleRgb(unsigned c, double k);

}  // namespace cicerone::sim
