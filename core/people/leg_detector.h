#pragma once

#include <vector>

#include "core/people/leg_candidate.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct LegDetectorOptions {
  /// β of τᵢ = β·sᵢ·sin ϑ (eq. 11): how many beam spacings of depth change still count as one
  /// continuous surface. Larger tolerates more noise, merges more objects.
  double beta = 3.0;
  /// Lower bound of τ (m): at close range β·s·sin ϑ falls below the laser noise (σ ≈ 1 cm gives
  /// differences of ≈ 1.4 cm between neighbours) and the curvature of a leg's surface.
  double min_threshold = 0.06;
  double min_width = 0.10;  ///< a human leg's diameter (m), the paper's 0.1–0.25 m
  double max_width = 0.25;
  /// Allowed shortfall below min_width (m): the beams at a leg's grazing edges miss or break
  /// away, so the visible chord of a 0.10 m leg measures 0.08–0.10 m.
  double width_tolerance = 0.025;
  /// Intervals up to this width are kept as "both legs" blobs (two legs side by side with no
  /// gap the laser can see through). 0 disables them.
  double max_both_legs_width = 0.45;
  double min_range = 0.2;  ///< m from the laser; nearer readings are the robot itself or noise
  double max_range = 8.0;  ///< m; farther legs get too few beams to be told apart
};

/// The scan-interval leg detector of Milella et al. (§3.1, eqs. 1–11). Stateless apart from its
/// options; detect() reuses the caller's vector to avoid allocations at 10+ Hz.
class LegDetector {
 public:
  explicit LegDetector(LegDetectorOptions options = {}) : options_(options) {}

  /// Leg-shaped intervals of `scan`, positions in the laser frame.
  void detect(const sensors::LaserScan& scan, std::vector<LegCandidate>& out) const;
  std::vector<LegCandidate> detect(const sensors::LaserScan& scan) const {
    std::vector<LegCandidate> out;
    detect(scan, out);
    return out;
  }

  const LegDetectorOptions& options() const { return options_; }

 private:
  LegDetectorOptions options_;
};

}  // namespace cicerone::people
