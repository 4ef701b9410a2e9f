#include "core/sim/painting_art.h"

#include <algorithm>
#include <cmath>

#include "core/sim/procedural_material.h"
#include "core/sim/procedural_noise.h"

namespace cicerone::sim {
namespace {

double pick(std::uint32_t seed, int k) { return hash2(k, 977, seed); }

}  // namespace

bool isKnownPaintingStyle(const std::string& s) {
  return s == "landscape" || s == "portrait" || s == "abstract" || s == "seascape";
}

PaintingArt::PaintingArt(const std::string& style, unsigned seed) : seed_(seed) {
  if (style == "portrait")
    style_ = Style::Portrait;
  else if (style == "abstract")
    style_ = Style::Abstract;
  else if (style == "seascape")
    style_ = Style::Seascape;
  horizon_ = 0.42 + 0.2 * pick(seed, 0);
  sun_s_ = 0.15 + 0.7 * pick(seed, 1);
  sun_t_ = 0.1 + 0.2 * pick(seed, 2);
  feature_ = 0.2 + 0.6 * pick(seed, 3);
  static const unsigned kStrong[] = {0xc8281e, 0x1e3c96, 0xf0c828, 0x1e1e1e,
                                     0x2a8c50, 0xe07020, 0x7a2a8c, 0xf2efe6};
  for (int i = 0; i < 5; ++i) palette_[i] = kStrong[unsigned(pick(seed, 10 + i) * 8) % 8];
  if (style_ == Style::Abstract) {
    // Recursive splits of the canvas into coloured blocks (a Mondrian-like composition).
    std::vector<Block> todo{{0, 0, 1, 1, 0}};
    int k = 20;
    while (!todo.empty()) {
      Block b = todo.back();
      todo.pop_back();
      const double w = b.s1 - b.s0, h = b.t1 - b.t0;
      if ((w < 0.25 && h < 0.25) || (blocks_.size() + todo.size() > 14) ||
          (w * h < 0.2 && pick(seed, k++) < 0.3)) {
        const double r = pick(seed, k++);
        b.colour = r < 0.55 ? 0xf2efe6 : palette_[unsigned(r * 97) % 5];
        blocks_.push_back(b);
        continue;
      }
      const double f = 0.3 + 0.4 * pick(seed, k++);
      if (w >= h) {
        const double m = b.s0 + f * w;
        todo.push_back({b.s0, b.t0, m, b.t1, 0});
        todo.push_back({m, b.t0, b.s1, b.t1, 0});
      } else {
        const double m = b.t0 + f * h;
        todo.push_back({b.s0, b.t0, b.s1, m, 0});
        todo.push_back({b.s0, m, b.s1, b.t1, 0});
      }
    }
  }
}

unsigned PaintingArt::sample(double s, double t) const {
  unsigned c = 0;
  switch (style_) {
    case Style::Landscape:
      c = landscape(s, t);
      break;
    case Style::Seascape:
      c = seascape(s, t);
      break;
    case Style::Portrait:
      c = portrait(s, t);
      break;
    case Style::Abstract:
      c = abstract(s, t);
      break;
  }
  // Brush texture and a slightly darkened, varnished edge.
  const double brush = 0.94 + 0.1 * valueNoise(s * 60.0, t * 25.0, seed_ + 5);
  const double edge = std::min({s, 1.0 - s, t, 1.0 - t});
  return scaleRgb(c, brush * (edge < 0.08 ? 0.85 + 0.15 * edge / 0.08 : 1.0));
}

unsigned PaintingArt::sky(double s, double t, double horizon) const {
  const double k = std::clamp(t / horizon, 0.0, 1.0);
  unsigned c = mixRgb(0x2c5aa0, 0xcfe0ee, k);
  const double cloud = fractalNoise(s * 5.0, t * 12.0, 4, seed_ + 1);
  if (cloud > 0.55) c = mixRgb(c, 0xf4f4f0, std::min(1.0, (cloud - 0.55) * 4.0));
  const double ds = (s - sun_s_) * 1.3, dt = t - sun_t_;
  const double r2 = ds * ds + dt * dt;
  if (r2 < 0.0036) return 0xfff0b0;
  if (r2 < 0.02) c = mixRgb(c, 0xffe8a0, 0.5 * (1.0 - r2 / 0.02));
  return c;
}

unsigned PaintingArt::landscape(double s, double t) const {
  const double mountains = horizon_ - 0.05 - 0.22 * fractalNoise(s * 3.0, 0.5, 4, seed_ + 2);
  const double hills = horizon_ + 0.06 + 0.06 * std::sin(s * 7.0 + feature_ * 6.0) +
                       0.04 * fractalNoise(s * 6.0, 1.5, 3, seed_ + 3);
  if (t < mountains) return sky(s, t, horizon_);
  if (t < hills) {
    const double snow = mountains + 0.03;
    if (t < snow && mountains < horizon_ - 0.15) return 0xe8ecf0;
    return mixRgb(0x6a7890, 0x8898a8, fractalNoise(s * 20, t * 20, 2, seed_ + 4));
  }
  // Fields with a river of light and a few trees.
  const double n = fractalNoise(s * 8.0, t * 14.0, 4, seed_ + 6);
  unsigned ground = mixRgb(0x3c6e28, 0x9aa040, n);
  const double tree = hash2(std::int64_t(s * 14.0), 3, seed_ + 8);
  const double tx = s * 14.0 - std::floor(s * 14.0) - 0.5;
  if (tree > 0.6 && t > hills && t < hills + 0.12 &&
      std::abs(tx) < 0.35 * (t - hills) / 0.12 + 0.05) {
    ground = 0x1e4018;
  }
  const double river = std::abs(s - feature_ - 0.25 * (t - hills) * std::sin(t * 9.0));
  if (river < 0.02 + 0.08 * (t - hills)) ground = mixRgb(ground, 0x9cc0d8, 0.8);
  return ground;
}

unsigned PaintingArt::seascape(double s, double t) const {
  if (t < horizon_) {
    unsigned c = sky(s, t, horizon_);
    // A sailing boat on the horizon.
    const double bs = s - feature_, bt = horizon_ - t;
    if (bt < 0.18 && bs > 0.0 && bs < 0.1 * (1.0 - bt / 0.18)) c = 0xf8f6ee;
    if (bt < 0.025 && std::abs(bs) < 0.07) c = 0x503020;
    return c;
  }
  const double depth = (t - horizon_) / (1.0 - horizon_);
  unsigned sea = mixRgb(0x3a6c98, 0x173a5c, depth);
  const double wave = std::sin(t * 140.0 + 6.0 * fractalNoise(s * 6.0, t * 30.0, 3, seed_ + 9));
  if (wave > 0.85) sea = mixRgb(sea, 0xe8f0f4, (wave - 0.85) * 4.0);
  if (std::abs(s - sun_s_) < 0.06 * (1.0 - depth) && wave > 0.3) sea = mixRgb(sea, 0xfff0b0, 0.6);
  return sea;
}

unsigned PaintingArt::portrait(double s, double t) const {
  const unsigned background = mixRgb(0x3a3020, 0x141810, t);
  const double cs = 0.5 + 0.08 * (feature_ - 0.5);
  // Shoulders and clothing.
  const double shoulders = (s - cs) / 0.42, st = (t - 1.05) / 0.38;
  if (shoulders * shoulders + st * st < 1.0) return scaleRgb(palette_[0], 0.5 + 0.3 * (1.0 - t));
  // Neck.
  if (std::abs(s - cs) < 0.06 && t > 0.5 && t < 0.72) return 0xb07850;
  // Hair behind and above the face.
  const double hs = (s - cs) / 0.2, ht = (t - 0.34) / 0.24;
  const double fs = (s - cs) / 0.15, ft = (t - 0.4) / 0.2;
  const double face = fs * fs + ft * ft;
  if (face < 1.0) {
    const double light = 0.8 + 0.25 * (0.5 - (s - cs));  // lit from the left
    unsigned c = scaleRgb(0xe0a880, light);
    const double ey = (t - 0.37) / 0.02;
    for (double ex : {cs - 0.06, cs + 0.06}) {
      const double e = (s - ex) / 0.03;
      if (e * e + ey * ey < 1.0) c = 0x2a1a10;
    }
    const double mx = (s - cs) / 0.05, my = (t - 0.5) / 0.012;
    if (mx * mx + my * my < 1.0) c = 0xa03c3c;
    return c;
  }
  if (hs * hs + ht * ht < 1.0 && t < 0.45) return scaleRgb(0x3a2410, 0.7 + 0.5 * feature_);
  return background;
}

unsigned PaintingArt::abstract(double s, double t) const {
  for (const Block& b : blocks_) {
    if (s >= b.s0 && s <= b.s1 && t >= b.t0 && t <= b.t1) {
      const double edge = std::min({s - b.s0, b.s1 - s, t - b.t0, b.t1 - t});
      return edge < 0.012 ? 0x141414 : b.colour;  // black lines between the blocks
    }
  }
  return 0xf2efe6;
}

}  // namespace cicerone::sim
