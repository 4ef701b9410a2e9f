#include "core/modeling/wall_builder.h"

#include <algorithm>
#include <cmath>

#include "core/modeling/grid_visibility.h"

namespace cicerone::modeling {
namespace {

struct Projected {
  double s;
  std::int32_t scan;
};

WallCandidate makeWall(const LineFit& fit, const std::vector<Projected>& points, std::size_t first,
                       std::size_t last, double bin) {
  WallCandidate w;
  const double s0 = points[first].s, s1 = points[last].s;
  w.a = fit.pointAt(s0);
  w.b = fit.pointAt(s1);
  w.support = int(last - first + 1);
  std::vector<std::int32_t> scans;
  scans.reserve(last - first + 1);
  for (std::size_t k = first; k <= last; ++k) scans.push_back(points[k].scan);
  std::sort(scans.begin(), scans.end());
  w.scans = int(std::unique(scans.begin(), scans.end()) - scans.begin());
  const int bins = std::max(1, int(std::ceil((s1 - s0) / bin)));
  std::vector<bool> seen(std::size_t(bins), false);
  for (std::size_t k = first; k <= last; ++k)
    seen[std::size_t(std::min(bins - 1, int((points[k].s - s0) / bin)))] = true;
  w.coverage = double(std::count(seen.begin(), seen.end(), true)) / bins;
  return w;
}

/// Drops short clusters of returns standing alone in a gap wider than a door (a person who
/// stood in a doorway long enough to be mapped, a post): split in two by them, the gap would
/// be two narrow ones and be closed. Whether the whole gap is a door is then for the grid to
/// say (seen through or not). Clusters at the line's ends are kept: they may be a wall's end.
void dropLoneBlobs(std::vector<Projected>& points, double door) {
  constexpr double kInCluster = 0.1;  // m between returns of one cluster (2 cells)
  constexpr double kBlob = 0.25;      // m: a leg or a post, not a stretch of wall
  std::vector<std::pair<std::size_t, std::size_t>> clusters;  // [first, last]
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k == 0 || points[k].s - points[k - 1].s > kInCluster) clusters.push_back({k, k});
    else clusters.back().second = k;
  }
  std::vector<bool> drop(points.size(), false);
  for (std::size_t c = 1; c + 1 < clusters.size(); ++c) {
    const auto [first, last] = clusters[c];
    const double before = points[clusters[c - 1].second].s, after = points[clusters[c + 1].first].s;
    if (points[last].s - points[first].s < kBlob && after - before >= door)
      for (std::size_t k = first; k <= last; ++k) drop[k] = true;
  }
  std::size_t out = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!drop[k]) points[out++] = points[k];
  points.resize(out);
}

}  // namespace

std::vector<WallCandidate> buildWalls(const std::vector<LineCluster>& lines,
                                      const std::vector<ScanSegment>& segments,
                                      const PointStore& store, const slam::ProbabilityGrid* grid,
                                      const WallOptions& options) {
  std::vector<WallCandidate> walls;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::int32_t> point_scans;
  std::vector<Projected> projected;
  for (const auto& line : lines) {
    points.clear();
    point_scans.clear();
    for (std::uint32_t k : line.segments)
      for (std::uint32_t i : segments[k].points) {
        points.push_back(store.points[i]);
        point_scans.push_back(store.scan[i]);
      }
    // Refit over the inliers: pieces that joined at the edge of the offset tolerance, and
    // returns of things standing against the wall, must not tilt it.
    LineFit fit = line.fit;
    for (int round = 0; round < 2; ++round) {
      LineFit refit;
      for (const auto& p : points)
        if (std::abs(fit.distance(p)) <= options.inlier_distance) refit.add(p);
      if (refit.count() < 2) break;
      fit = refit;
    }
    projected.clear();
    for (std::size_t k = 0; k < points.size(); ++k)
      if (std::abs(fit.distance(points[k])) <= options.inlier_distance)
        projected.push_back({fit.along(points[k]), point_scans[k]});
    if (projected.size() < std::size_t(options.min_support)) continue;
    std::sort(projected.begin(), projected.end(),
              [](const Projected& x, const Projected& y) { return x.s < y.s; });
    if (grid) dropLoneBlobs(projected, options.close_gap);

    // Walk along the line; a wide gap that the robot saw through is a door: the wall ends there.
    std::size_t first = 0;
    auto emit = [&](std::size_t last) {
      WallCandidate w = makeWall(fit, projected, first, last, options.coverage_bin);
      if (w.length() >= options.min_length && w.support >= options.min_support &&
          w.scans >= options.min_scans)
        walls.push_back(w);
    };
    for (std::size_t k = 1; k < projected.size(); ++k) {
      const double gap = projected[k].s - projected[k - 1].s;
      if (gap < options.close_gap) continue;
      const bool seen_through =
          !grid || seenFreeFraction(*grid, fit.pointAt(projected[k - 1].s),
                                    fit.pointAt(projected[k].s)) >= options.min_seen_free;
      if (!seen_through) continue;
      emit(k - 1);
      first = k;
    }
    emit(projected.size() - 1);
  }
  return walls;
}

}  // namespace cicerone::modeling
