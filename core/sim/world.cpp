#include "core/sim/world.h"

#include <limits>

namespace cicerone::sim {

std::pair<Eigen::Vector2d, Eigen::Vector2d> World::bounds() const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo(kInf, kInf), hi(-kInf, -kInf);
  for (const Wall& w : walls) {
    for (const Eigen::Vector2d& p : w.polyline) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (lo.x() > hi.x()) return {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // no walls
  return {lo, hi};
}

std::vector<geometry::Segment2> World::wallSegments() const {
  std::vector<geometry::Segment2> out;
  for (const Wall& w : walls)
    for (std::size_t i = 0; i + 1 < w.polyline.size(); ++i) out.push_back({w.polyline[i], w.polyline[i + 1]});
  return out;
}

const Walk* World::findTour(const std::string& tour_name) const {
  if (tours.empty()) return nullptr;
  if (tour_name.empty()) return &tours.front();
  for (const Walk& t : tours) {
    if (t.name == tour_name) return &t;
  }
  return nullptr;
}

}  // namespace cicerone::sim
