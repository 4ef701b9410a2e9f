#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cicerone::sim {

/// A procedural picture ("landscape", "portrait", "abstract", "seascape"): its composition is
/// drawn from the seed once, then sampled at (s, t) in [0, 1]^2, s left to right, t top to
/// bottom. The frame is not part of it (see texture.cpp).
class PaintingArt {
 public:
  PaintingArt(const std::string& style, unsigned seed);
  unsigned sample(double s, double t) const;  ///< packed 0xRRGGBB

 private:
  enum class Style { Landscape, Portrait, Abstract, Seascape };
  unsigned landscape(double s, double t) const;
  unsigned seascape(double s, double t) const;
  unsigned portrait(double s, double t) const;
  unsigned abstract(double s, double t) const;
  unsigned sky(double s, double t, double horizon) const;

  Style style_ = Style::Landscape;
  std::uint32_t seed_ = 0;
  double horizon_ = 0.5;
  double sun_s_ = 0.3, sun_t_ = 0.2;
  double feature_ = 0.5;  ///< boat position, face offset...
  unsigned palette_[5] = {};
  struct Block {
    double s0, t0, s1, t1;
    unsigned colour;
  };
  std::vector<Block> blocks_;  ///< abstract compositions
};

}  // namespace cicerone::sim
