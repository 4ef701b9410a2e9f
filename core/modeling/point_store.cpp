#include "core/modeling/point_store.h"

#include <numeric>

namespace cicerone::modeling {

std::size_t PointStore::kept() const {
  return std::size_t(std::accumulate(keep.begin(), keep.end(), std::size_t(0)));
}

PointStore gatherPoints(const std::vector<MapScan>& scans) {
  PointStore store;
  std::size_t total = 0;
  for (const auto& s : scans) total += s.points.size();
  store.points.reserve(total);
  store.scan.reserve(total);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    store.scan_begin.push_back(store.points.size());
    store.origin.push_back(scans[s].origin);
    store.angle_increment.push_back(scans[s].angle_increment);
    for (const auto& p : scans[s].points) {
      store.points.push_back(p);
      store.scan.push_back(std::int32_t(s));
    }
  }
  store.scan_begin.push_back(store.points.size());
  store.keep.assign(store.points.size(), 1);
  return store;
}

}  // namespace cicerone::modeling
