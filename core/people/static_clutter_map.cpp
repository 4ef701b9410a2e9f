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

void StaticClutterMap::expire(double t) {
  std::erase_if(cells_, [&](const auto& kv) { return t - kv.second.last > options_.memory; });
}

}  // namespace cicerone::people
