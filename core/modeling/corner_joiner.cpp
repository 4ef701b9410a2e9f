#include "core/modeling/corner_joiner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "core/geometry/segment.h"
#include "core/modeling/grid_visibility.h"

namespace cicerone::modeling {
namespace {

struct Move {
  double cost;
  std::size_t i, j;
  int end_i, end_j;  ///< end_j < 0: a T, only wall i moves
  Eigen::Vector2d to;
};

Eigen::Vector2d& endOf(WallCandidate& w, int e) { return e == 0 ? w.a : w.b; }

/// Whether an end of wall `wall` (0: a, 1: b) may move to `to`, `move` metres away.
using EndMoveAllowed =
    std::function<bool(std::size_t wall, int end, const Eigen::Vector2d& to, double move)>;

/// Collects every L and T move of at most max_move that `allowed` accepts, and makes them from
/// the smallest up, each end at most once.
void joinEnds(std::vector<WallCandidate>& walls, double min_angle, double max_move,
              const EndMoveAllowed& allowed) {
  const std::size_t n = walls.size();
  std::vector<Move> moves;
  const double sin_min = std::sin(min_angle);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const WallCandidate& wi = walls[i];
      const WallCandidate& wj = walls[j];
      const Eigen::Vector2d di = (wi.b - wi.a).normalized(), dj = (wj.b - wj.a).normalized();
      const double cross = di.x() * dj.y() - di.y() * dj.x();
      if (std::abs(cross) < sin_min) continue;
      // wi.a + t di = wj.a + u dj
      const Eigen::Vector2d r = wj.a - wi.a;
      const double t = (r.x() * dj.y() - r.y() * dj.x()) / cross;
      const double u = (r.x() * di.y() - r.y() * di.x()) / cross;
      const Eigen::Vector2d x = wi.a + t * di;
      const double li = wi.length(), lj = wj.length();
      const int ei = t < 0.5 * li ? 0 : 1, ej = u < 0.5 * lj ? 0 : 1;
      const double move_i = ei == 0 ? std::abs(t) : std::abs(t - li);
      const double move_j = ej == 0 ? std::abs(u) : std::abs(u - lj);
      if (move_i > max_move || !allowed(i, ei, x, move_i)) continue;
      if (move_j <= max_move && allowed(j, ej, x, move_j)) {
        if (i < j) moves.push_back({move_i + move_j, i, j, ei, ej, x});  // each L once
      } else if (u > 0.0 && u < lj) {
        moves.push_back({move_i, i, j, ei, -1, x});
      }
    }
  std::sort(moves.begin(), moves.end(), [](const Move& x, const Move& y) {
    if (x.cost != y.cost) return x.cost < y.cost;
    return std::tie(x.i, x.j, x.end_i, x.end_j) < std::tie(y.i, y.j, y.end_i, y.end_j);
  });
  std::vector<bool> moved(2 * n, false);
  for (const Move& m : moves) {
    const std::size_t ki = 2 * m.i + std::size_t(m.end_i);
    if (moved[ki]) continue;
    if (m.end_j >= 0) {
      const std::size_t kj = 2 * m.j + std::size_t(m.end_j);
      if (moved[kj]) continue;
      moved[kj] = true;
      endOf(walls[m.j], m.end_j) = m.to;
    }
    moved[ki] = true;
    endOf(walls[m.i], m.end_i) = m.to;
  }
}

}  // namespace

void joinCorners(std::vector<WallCandidate>& walls, const CornerOptions& options) {
  joinEnds(walls, options.min_angle, options.max_extension,
           [](std::size_t, int, const Eigen::Vector2d&, double) { return true; });
}

void joinHiddenJunctions(std::vector<WallCandidate>& walls, const slam::ProbabilityGrid& grid,
                         const CornerOptions& options, double min_seen_free,
                         double corner_tolerance) {
  const std::size_t n = walls.size();
  if (options.max_unseen_extension <= options.max_extension) return;
  // Ends already at a corner or on another wall stay where the first pass put them.
  std::vector<bool> loose(2 * n, true);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const geometry::Segment2 sj{walls[j].a, walls[j].b};
      if (sj.distanceTo(walls[i].a) <= corner_tolerance) loose[2 * i] = false;
      if (sj.distanceTo(walls[i].b) <= corner_tolerance) loose[2 * i + 1] = false;
    }
  joinEnds(walls, options.min_angle, options.max_unseen_extension,
           [&](std::size_t w, int e, const Eigen::Vector2d& to, double move) {
             if (!loose[2 * w + std::size_t(e)]) return false;
             const Eigen::Vector2d end = e == 0 ? walls[w].a : walls[w].b;
             const Eigen::Vector2d other = e == 0 ? walls[w].b : walls[w].a;
             const bool outward = (to - end).dot(end - other) > 0.0;
             if (!outward) return move <= options.max_extension;
             return move <= options.max_extension ||
                    seenFreeFraction(grid, end, to) < min_seen_free;
           });
}

std::size_t dropSmallGroups(std::vector<WallCandidate>& walls, double min_extent,
                            const TopologyOptions& topology) {
  const double tolerance = topology.corner_tolerance;
  const std::size_t n = walls.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const geometry::Segment2 sj{walls[j].a, walls[j].b};
      if (sj.distanceTo(walls[i].a) <= tolerance || sj.distanceTo(walls[i].b) <= tolerance)
        parent[root(i)] = root(j);
    }
  std::vector<Eigen::Vector2d> lo(n, Eigen::Vector2d::Constant(1e300)),
      hi(n, Eigen::Vector2d::Constant(-1e300));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t g = root(i);
    lo[g] = lo[g].cwiseMin(walls[i].a).cwiseMin(walls[i].b);
    hi[g] = hi[g].cwiseMax(walls[i].a).cwiseMax(walls[i].b);
  }
  auto large = [&](std::size_t i) { return (hi[root(i)] - lo[root(i)]).norm() >= min_extent; };
  // Whether wall i lies on the line of wall j, near enough along it to be the same wall.
  auto continues = [&](std::size_t i, std::size_t j) {
    const WallCandidate& wi = walls[i];
    const WallCandidate& wj = walls[j];
    const Eigen::Vector2d u = (wj.b - wj.a).normalized();
    if (std::abs(u.dot((wi.b - wi.a).normalized())) < std::cos(topology.collinear_angle))
      return false;
    const Eigen::Vector2d normal(-u.y(), u.x());
    if (std::abs(normal.dot(wi.a - wj.a)) > topology.collinear_offset ||
        std::abs(normal.dot(wi.b - wj.a)) > topology.collinear_offset)
      return false;
    const double s0 = u.dot(wi.a - wj.a), s1 = u.dot(wi.b - wj.a);
    const double gap = std::max({std::min(s0, s1) - wj.length(), -std::max(s0, s1), 0.0});
    return gap <= topology.max_opening_width;
  };
  std::vector<WallCandidate> kept;
  for (std::size_t i = 0; i < n; ++i) {
    bool keep = large(i);
    for (std::size_t j = 0; j < n && !keep; ++j) keep = j != i && large(j) && continues(i, j);
    if (keep) kept.push_back(walls[i]);
  }
  const std::size_t dropped = n - kept.size();
  walls = std::move(kept);
  return dropped;
}

}  // namespace cicerone::modeling
