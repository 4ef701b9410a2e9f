#pragma once

#include <cstdint>
#include <random>

namespace cicerone::sim {

/// The simulator's seeded random source. The engine (mt19937_64) is fully specified by the
/// standard; the distributions are written here so that a seed gives the same numbers with any
/// standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// A seed for an independent stream, so that switching one sensor on does not shift the noise
  /// of another (splitmix64 of seed and stream).
  static std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t nextBits() { return engine_(); }
  /// Uniform in [0, 1).
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, the spare value kept for the next call).
  double gaussian();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace cicerone::sim
