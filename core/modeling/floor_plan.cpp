#include "core/modeling/floor_plan.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/geometry/segment.h"

namespace cicerone::modeling {
namespace {

/// Union-find over wall ends (index 2 * wall + end).
class EndGroups {
 public:
  explicit EndGroups(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t i, std::size_t j) { parent_[root(i)] = root(j); }

 private:
  std::vector<std::size_t> parent_;
};

geometry::Segment2 segmentOf(const Wall& w) { return {w.a, w.b}; }

}  // namespace

Eigen::Vector2d Wall::direction() const {
  const Eigen::Vector2d d = b - a;
  const double n = d.norm();
  return n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::UnitX();
}

const Wall* FloorPlan::findWall(int id) const {
  for (const auto& w : walls)
    if (w.id == id) return &w;
  return nullptr;
}

Wall* FloorPlan::findWall(int id) {
  for (auto& w : walls)
    if (w.id == id) return &w;
  return nullptr;
}

int FloorPlan::nextComputedId() const {
  int next = 1;
  for (const auto& w : walls)
    if (w.id < kFirstEditId) next = std::max(next, w.id + 1);
  return next;
}

void deriveTopology(FloorPlan& plan, const TopologyOptions& options) {
  const auto& walls = plan.walls;
  const std::size_t n = walls.size();
  plan.corners.clear();
  plan.openings.clear();

  // Corners: ends that touch each other, or touch another wall's side (T junction).
  EndGroups groups(2 * n);
  std::vector<std::vector<int>> through(2 * n);  // walls an end touches from the side
  for (std::size_t i = 0; i < n; ++i)
    for (int ei = 0; ei < 2; ++ei) {
      const Eigen::Vector2d& p = walls[i].end(WallEnd(ei));
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        bool touched_an_end = false;
        for (int ej = 0; ej < 2; ++ej)
          if ((walls[j].end(WallEnd(ej)) - p).norm() <= options.corner_tolerance) {
            groups.join(2 * i + std::size_t(ei), 2 * j + std::size_t(ej));
            touched_an_end = true;
          }
        if (!touched_an_end && segmentOf(walls[j]).distanceTo(p) <= options.corner_tolerance)
          through[2 * i + std::size_t(ei)].push_back(walls[j].id);
      }
    }
  std::vector<std::vector<std::size_t>> members(2 * n);
  for (std::size_t k = 0; k < 2 * n; ++k) members[groups.root(k)].push_back(k);
  for (const auto& group : members) {
    if (group.empty()) continue;
    std::vector<int> ids;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int corner_id = -1;
    for (std::size_t k : group) {
      const Wall& w = walls[k / 2];
      ids.push_back(w.id);
      sum += w.end(WallEnd(k % 2));
      const int key = 2 * w.id + int(k % 2);
      if (corner_id < 0 || key < corner_id) corner_id = key;
      ids.insert(ids.end(), through[k].begin(), through[k].end());
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (ids.size() < 2) continue;  // a free end (door jamb, unobserved end) is no corner
    plan.corners.push_back({corner_id, sum / double(group.size()), std::move(ids)});
  }
  std::sort(plan.corners.begin(), plan.corners.end(),
            [](const Corner& x, const Corner& y) { return x.id < y.id; });

  // Openings: for each free end, the nearest collinear wall end facing it across a gap.
  struct Gap {
    std::size_t i, j;
    int ei, ej;
    double width;
  };
  std::vector<Gap> gaps;
  const double cos_max = std::cos(options.collinear_angle);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Wall& wi = walls[i];
      const Wall& wj = walls[j];
      if (std::abs(wi.direction().dot(wj.direction())) < cos_max) continue;
      const Eigen::Vector2d normal(-wi.direction().y(), wi.direction().x());
      if (std::abs(normal.dot(wj.a - wi.a)) > options.collinear_offset ||
          std::abs(normal.dot(wj.b - wi.a)) > options.collinear_offset)
        continue;
      // Along wi's direction: the walls must not overlap.
      const Eigen::Vector2d u = wi.direction();
      const double i0 = 0.0, i1 = wi.length();
      const double j0 = u.dot(wj.a - wi.a), j1 = u.dot(wj.b - wi.a);
      const double jmin = std::min(j0, j1), jmax = std::max(j0, j1);
      if (jmin >= i1 + options.corner_tolerance) {
        gaps.push_back({i, j, 1, j0 < j1 ? 0 : 1, jmin - i1});
      } else if (jmax <= i0 - options.corner_tolerance) {
        gaps.push_back({i, j, 0, j0 > j1 ? 0 : 1, i0 - jmax});
      }
    }
  std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) { return x.width < y.width; });
  std::vector<bool> end_used(2 * n, false);
  for (const Gap& g : gaps) {
    if (g.width > options.max_opening_width) break;
    const std::size_t ki = 2 * g.i + std::size_t(g.ei), kj = 2 * g.j + std::size_t(g.ej);
    if (end_used[ki] || end_used[kj]) continue;
    end_used[ki] = end_used[kj] = true;
    plan.openings.push_back({walls[g.i].id, walls[g.j].id, walls[g.i].end(WallEnd(g.ei)),
                             walls[g.j].end(WallEnd(g.ej))});
  }
}

}  // namespace cicerone::modeling
