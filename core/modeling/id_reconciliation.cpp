#include "core/modeling/id_reconciliation.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

namespace cicerone::modeling {
namespace {

/// Length of new_wall's overlap with old_wall along old_wall's line, or 0 if they are not the
/// same wall by angle and offset.
double overlap(const Wall& old_wall, const Wall& new_wall, const ReconcileOptions& options) {
  const Eigen::Vector2d u = old_wall.direction();
  if (std::abs(u.dot(new_wall.direction())) < std::cos(options.max_angle)) return 0.0;
  const Eigen::Vector2d normal(-u.y(), u.x());
  if (std::abs(normal.dot(new_wall.a - old_wall.a)) > options.max_offset ||
      std::abs(normal.dot(new_wall.b - old_wall.a)) > options.max_offset)
    return 0.0;
  const double s0 = u.dot(new_wall.a - old_wall.a), s1 = u.dot(new_wall.b - old_wall.a);
  const double lo = std::max(0.0, std::min(s0, s1));
  const double hi = std::min(old_wall.length(), std::max(s0, s1));
  const double shared = hi - lo;
  const double shorter = std::min(old_wall.length(), new_wall.length());
  return shorter > 0 && shared >= options.min_overlap * shorter ? shared : 0.0;
}

}  // namespace

int reconcileIds(const FloorPlan& old_plan, FloorPlan& new_plan, const ReconcileOptions& options,
                 const TopologyOptions& topology) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // overlap, old, new
  for (std::size_t i = 0; i < old_plan.walls.size(); ++i) {
    if (old_plan.walls[i].id >= kFirstEditId) continue;
    for (std::size_t j = 0; j < new_plan.walls.size(); ++j)
      if (const double o = overlap(old_plan.walls[i], new_plan.walls[j], options); o > 0)
        pairs.emplace_back(o, i, j);
  }
  // Longest overlap first; ties by index, so the result never depends on sort stability.
  std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) {
    if (std::get<0>(x) != std::get<0>(y)) return std::get<0>(x) > std::get<0>(y);
    return std::tie(std::get<1>(x), std::get<2>(x)) < std::tie(std::get<1>(y), std::get<2>(y));
  });
  std::vector<bool> old_taken(old_plan.walls.size(), false);
  std::vector<int> new_id(new_plan.walls.size(), 0);
  int kept = 0;
  for (const auto& [o, i, j] : pairs) {
    if (old_taken[i] || new_id[j] != 0) continue;
    old_taken[i] = true;
    const Wall& old_wall = old_plan.walls[i];
    Wall& w = new_plan.walls[j];
    new_id[j] = old_wall.id;
    if (w.direction().dot(old_wall.direction()) < 0) std::swap(w.a, w.b);
    ++kept;
  }
  int next = std::max(old_plan.nextComputedId(), 1);
  for (std::size_t j = 0; j < new_plan.walls.size(); ++j)
    new_plan.walls[j].id = new_id[j] != 0 ? new_id[j] : next++;
  std::sort(new_plan.walls.begin(), new_plan.walls.end(),
            [](const Wall& x, const Wall& y) { return x.id < y.id; });
  deriveTopology(new_plan, topology);
  return kept;
}

}  // namespace cicerone::modeling
