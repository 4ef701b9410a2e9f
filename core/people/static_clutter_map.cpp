#include "core/people/static_clutter_map.h"

#include <cmath>
#include <limits>

namespace cicerone::people {

void StaticClutterMap::observe(const Eigen::Vector2d& p, double t) {
  const int ix = int(std::floor(p.x() / options_.cell)),
            iy = int(std::floor(p.y() / options_.cell));
  auto [it, inserted] = cells_.try_emplace(key(ix, iy), Cell{t, t});
  Cell& c = it->second;
  if (!inserted) {
    if (t - c.last > options_.max_gap && c.first > -1e300) c.first = t;  // a new streak
    c.last = t;
  }
}

void StaticClutterMap::markStatic(const Eigen::Vector2d& p, double t) {
  const int ix = int(std::floor(p.x() / options_.cell)),
            iy = int(std::floor(p.y() / options_.cell));
  cells_[key(ix, iy)] = Cell{t - options_.static_time, t};
}

bool StaticClutterMap::isStatic(const Eigen::Vector2d& p, double t) const {
  const int ix = int(std::floor(p.x() / options_.cell)),
            iy = int(std::floor(p.y() / options_.cell));
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const auto it = cells_.find(key(ix + dx, iy + dy));
      if (it == cells_.end()) continue;
      const Cell& c = it->second;
      if (t - c.last <= options_.memory && c.last - c.first >= options_.static_time) return true;
    }
  }
  return false;
}

void StaticClutterMap::forgetSeenThrough(const sensors::LaserScan& scan,
                                         const geometry::Pose2& T_odom_laser) {
  if (cells_.empty() || scan.ranges.empty() || !(scan.angle_increment > 0.0f)) return;
  const geometry::Pose2 T_laser_odom = T_odom_laser.inverse();
  std::erase_if(cells_, [&](const auto& kv) {
    const int ix = int(kv.first >> 32), iy = int(std::int32_t(std::uint32_t(kv.first)));
    const Eigen::Vector2d centre((ix + 0.5) * options_.cell, (iy + 0.5) * options_.cell);
    const Eigen::Vector2d p = T_laser_odom * centre;
    const double d = p.norm();
    // Only where beams are dense enough not to miss a thin chair leg (3 cm): 2 cm apart.
    if (d < options_.cell || d * scan.angle_increment > options_.max_beam_gap) return false;
    // Seen through: every beam across the cell went on past it (or to no return at all). One
    // beam that ends in it keeps it: a thin chair leg fills a fraction of its cell.
    const double a = std::atan2(p.y(), p.x()), half = std::atan2(0.5 * options_.cell, d);
    const long lo = std::lround(std::ceil((a - half - scan.angle_min) / scan.angle_increment));
    const long hi = std::lround(std::floor((a + half - scan.angle_min) / scan.angle_increment));
    if (lo < 0 || hi >= long(scan.ranges.size()) || hi < lo) return false;
    for (long i = lo; i <= hi; ++i) {
      const float r = scan.ranges[size_t(i)];
      const bool past = scan.isValid(size_t(i)) ? double(r) > d + options_.cell
                                                : std::isfinite(r) && r >= scan.range_max;
      if (!past) return false;
    }
    return true;
  });
}

void StaticClutterMap::expire(double t) {
  std::erase_if(cells_, [&](const auto& kv) { return t - kv.second.last > options_.memory; });
}

}  // namespace cicerone::people
