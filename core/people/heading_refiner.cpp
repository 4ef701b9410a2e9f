#include "core/people/heading_refiner.h"

#include <cmath>
#include <limits>

namespace cicerone::people {

double HeadingRefiner::cost(double delta, int& matches) const {
  // Rotating the current laser by delta about its own origin shifts every bearing by delta
  // (the lever arm to the base centre changes the translation by under 2 mm: ignored).
  const int n = int(previous_ranges_.size());
  const double inc = double(previous_increment_), a0 = double(previous_angle_min_);
  const double cap = options_.outlier * options_.outlier;
  double sum = 0.0;
  matches = 0;
  for (size_t k = 0; k < bearings_.size(); ++k) {
    const double f = (bearings_[k] + delta - a0) / inc;
    const int j = int(std::floor(f));
    if (j < 0 || j + 1 >= n) continue;
    const double r0 = double(previous_ranges_[size_t(j)]);
    const double r1 = double(previous_ranges_[size_t(j + 1)]);
    if (!std::isfinite(r0) || !std::isfinite(r1)) continue;
    // Interpolate on a continuous surface, else take the nearer beam (an edge).
    const double w = f - double(j);
    const double r = std::abs(r0 - r1) < 0.1 ? r0 + w * (r1 - r0) : (w < 0.5 ? r0 : r1);
    const double e = r - ranges_[k];
    sum += std::min(e * e, cap);
    ++matches;
  }
  return sum;
}

geometry::Pose2 HeadingRefiner::refine(const sensors::LaserScan& scan,
                                       const geometry::Pose2& T_odom_laser) {
  geometry::Pose2 predicted = T_odom_laser;
  last_correction_ = 0.0;
  if (has_previous_) {
    const geometry::Pose2 motion = previous_odometry_.between(T_odom_laser);
    predicted = previous_refined_ * motion;
    const bool still = std::abs(motion.theta()) < options_.still_motion &&
                       motion.translation().norm() < options_.still_motion;
    if (!still && previous_increment_ != 0.0f) {
      // The current returns seen from the previous laser pose, as odometry has it.
      bearings_.clear();
      ranges_.clear();
      for (size_t i = 0; i < scan.ranges.size(); i += size_t(options_.beam_stride)) {
        if (!scan.isValid(i) || scan.ranges[i] > options_.max_range) continue;
        const Eigen::Vector2d p = motion * Eigen::Vector2d(scan.point(i).cast<double>());
        bearings_.push_back(std::atan2(p.y(), p.x()));
        ranges_.push_back(p.norm());
      }
      double best = std::numeric_limits<double>::infinity(), best_delta = 0.0;
      int best_matches = 0;
      auto tryDelta = [&](double delta) {
        int matches = 0;
        const double c = cost(delta, matches);
        // Mean cost, so that a rotation pushing beams out of the overlap gains nothing.
        const double mean = matches > 0 ? c / double(matches) : best;
        if (matches >= options_.min_matches && mean < best) {
          best = mean;
          best_delta = delta;
          best_matches = matches;
        }
      };
      // Coarse to fine: every 4th step over the whole range, then the steps around the best.
      const int steps = int(std::lround(options_.search / options_.step));
      for (int s = -steps; s <= steps; s += 4) tryDelta(double(s) * options_.step);
      const double coarse = best_delta;
      for (int s = -3; s <= 3; ++s)
        if (s != 0) tryDelta(coarse + double(s) * options_.step);
      if (best_matches >= options_.min_matches && std::abs(best_delta) < options_.search) {
        // Sub-step refinement: the vertex of the parabola through the best and its neighbours.
        int m0 = 0, m1 = 0;
        const double cm = cost(best_delta - options_.step, m0) / std::max(m0, 1);
        const double cp = cost(best_delta + options_.step, m1) / std::max(m1, 1);
        const double curvature = cm + cp - 2.0 * best;
        if (curvature > 0.0)
          best_delta += 0.5 * options_.step * (cm - cp) / curvature;
        // Bearings matched after a shift by delta: the laser turned delta more than odometry.
        last_correction_ = best_delta;
        predicted = previous_refined_ * motion * geometry::Pose2(0.0, 0.0, last_correction_);
      }
    }
  }
  has_previous_ = true;
  previous_ranges_ = scan.ranges;
  for (size_t i = 0; i < scan.ranges.size(); ++i)
    if (!scan.isValid(i)) previous_ranges_[i] = std::numeric_limits<float>::infinity();
  previous_angle_min_ = scan.angle_min;
  previous_increment_ = scan.angle_increment;
  previous_odometry_ = T_odom_laser;
  previous_refined_ = predicted;
  return predicted;
}

}  // namespace cicerone::people
