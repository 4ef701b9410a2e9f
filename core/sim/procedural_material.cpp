// Procedural surface materials, sampled in metres so that bricks and planks keep their real size
// whatever the resolution of the image they are drawn into.
#include "core/sim/procedural_material.h"

#include <cmath>

#include "core/sim/procedural_noise.h"
#include "core/sim/texture.h"

namespace cicerone::sim {
namespace {

bool parseHexColour(const std::string& s, unsigned& out) {
  if (s.size() != 7 || s[0] != '#') return false;
  unsigned v = 0;
  for (size_t i = 1; i < 7; ++i) {
    const char c = s[i];
    unsigned d;
    if (c >= '0' && c <= '9')
      d = unsigned(c - '0');
    else if (c >= 'a' && c <= 'f')
      d = unsigned(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F')
      d = unsigned(c - 'A' + 10);
    else
      return false;
    v = v * 16 + d;
  }
  out = v;
  return true;
}

unsigned plaster(double u, double v) {
  const double n = 0.93 + 0.07 * fractalNoise(u * 1.5, v * 1.5, 3, 11) +
                   0.025 * (hash2(std::int64_t(u * 400), std::int64_t(v * 400), 12) - 0.5);
  return packRgb(236 * n, 228 * n, 212 * n);
}

/// Running-bond courses of blocks `bw` x `bh` with mortar joints `joint` wide.
unsigned masonry(double u, double v, double bw, double bh, double joint, unsigned base,
                 unsigned mortar, double spread, std::uint32_t seed) {
  const double row = std::floor(v / bh);
  const double shifted = u + (std::fmod(row, 2.0) != 0.0 ? 0.5 * bw : 0.0);
  const double col = std::floor(shifted / bw);
  const double lu = shifted - col * bw, lv = v - row * bh;
  const double grain = fractalNoise(u * 12.0, v * 12.0, 2, seed + 7);
  if (lu < joint || lv < joint) return scaleRgb(mortar, 0.9 + 0.15 * grain);
  const double k = 1.0 - spread + 2.0 * spread * hash2(std::int64_t(col), std::int64_t(row), seed);
  return scaleRgb(base, k * (0.88 + 0.2 * grain));
}

unsigned wood(double u, double v) {
  // Vertical planks 0.12 m wide with grain running up them.
  const double plank = std::floor(u / 0.12);
  const double lu = u - plank * 0.12;
  if (lu < 0.004) return 0x3a2414;
  const double tone = 0.85 + 0.25 * hash2(std::int64_t(plank), 0, 31);
  const double ring =
      std::sin((lu * 90.0 + 6.0 * fractalNoise(lu * 8.0, v * 0.7 + plank * 5.0, 3, 32)));
  const double k = tone * (0.85 + 0.12 * ring);
  return packRgb(150 * k, 98 * k, 56 * k);
}

unsigned marble(double u, double v) {
  const double turb = fractalNoise(u * 1.2, v * 1.2, 4, 41);
  const double vein = std::abs(std::sin(u * 2.2 + v * 1.3 + turb * 9.0));
  const double k = std::pow(vein, 0.25);
  const unsigned white = packRgb(238, 236, 230), grey = packRgb(120, 122, 130);
  return mixRgb(grey, white, 0.35 + 0.65 * k);
}

}  // namespace

bool isKnownMaterial(const std::string& m) {
  unsigned c;
  return m == "plaster" || m == "brick" || m == "stone" || m == "wood" || m == "marble" ||
         parseHexColour(m, c);
}

unsigned sampleMaterial(const std::string& m, double u, double v) {
  if (m == "plaster") return plaster(u, v);
  if (m == "brick") return masonry(u, v, 0.225, 0.075, 0.01, 0xa04a32, 0xc8c2b8, 0.15, 21);
  if (m == "stone") return masonry(u, v, 0.6, 0.3, 0.012, 0xb4aa94, 0x8a8478, 0.12, 51);
  if (m == "wood") return wood(u, v);
  if (m == "marble") return marble(u, v);
  unsigned c;
  if (parseHexColour(m, c)) return c;
  return 0x808080;  // unknown: neutral grey (the loader rejects unknown names)
}

}  // namespace cicerone::sim
