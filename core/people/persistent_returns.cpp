#include "core/people/persistent_returns.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cicerone::people {

std::int64_t PersistentReturns::keyOf(const Eigen::Vector2d& p) const {
  const auto ix = std::int64_t(std::floor(p.x() / options_.cell));
  const auto iy = std::int64_t(std::floor(p.y() / options_.cell));
  return (ix << 32) ^ std::int64_t(std::uint32_t(iy));
}

Eigen::Vector2d PersistentReturns::placeOf(const sensors::LaserScan& scan,
                                           const geometry::Pose2& T_odom_laser, size_t beam) const {
  const double a = scan.angle(beam), d = double(scan.ranges[beam]) + options_.depth;
  return T_odom_laser * Eigen::Vector2d(d * std::cos(a), d * std::sin(a));
}

void PersistentReturns::observe(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser) {
  const double t = scan.timestamp;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r <= scan.range_min || r >= scan.range_max) continue;
    auto [it, inserted] = cells_.try_emplace(keyOf(placeOf(scan, T_odom_laser, i)), Cell{t, t, t});
    if (inserted) continue;
    Cell& c = it->second;
    if (t - c.last > options_.max_gap) c.first = t;  // a new streak
    if (t - c.last > options_.steady_gap) c.first_steady = t;
    c.last = t;
  }
}

double PersistentReturns::intervalHeldSince(const sensors::LaserScan& scan,
                                            const geometry::Pose2& T_odom_laser, int first,
                                            int last) const {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  double newest = -kNever;
  for (int i = std::max(first, 0); i <= last && i < int(scan.ranges.size()); ++i) {
    const float r = scan.ranges[size_t(i)];
    if (!std::isfinite(r) || r <= scan.range_min || r >= scan.range_max) continue;
    const auto it = cells_.find(keyOf(placeOf(scan, T_odom_laser, size_t(i))));
    if (it == cells_.end() || scan.timestamp - it->second.last > options_.steady_gap) return kNever;
    newest = std::max(newest, it->second.first_steady);
  }
  return newest == -kNever ? kNever : newest;  // no usable beam: nothing was there
}

double PersistentReturns::heldSince(const Eigen::Vector2d& p, double t) const {
  const auto it = cells_.find(keyOf(p));
  if (it == cells_.end() || t - it->second.last > options_.max_gap)
    return std::numeric_limits<double>::infinity();
  return it->second.first;
}

void PersistentReturns::expire(double t) {
  std::erase_if(cells_, [&](const auto& kv) { return t - kv.second.last > options_.memory; });
}

}  // namespace cicerone::people
