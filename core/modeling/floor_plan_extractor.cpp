#include "core/modeling/floor_plan_extractor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "core/modeling/corner_joiner.h"
#include "core/modeling/point_filters.h"
#include "core/modeling/point_store.h"
#include "core/modeling/scan_segmenter.h"
#include "core/modeling/segment_merger.h"
#include "core/modeling/wall_builder.h"

namespace cicerone::modeling {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// Confidence in [0, 1]: the observed fraction of the wall, discounted when few scans saw it.
double confidenceOf(const WallCandidate& w) {
  return w.coverage * (1.0 - std::exp(-w.scans / 5.0));
}

}  // namespace

std::string ExtractionReport::toString() const {
  char text[768];
  std::snprintf(
      text, sizeof text,
      "scans %zu, points %zu (%zu not confirmed by the grid, %zu outliers), scan pieces %zu, "
      "lines %zu, walls %zu (%zu more dropped as furniture)\n"
      "time %.3f s: filters %.3f, split-and-merge %.3f, merging %.3f, walls and corners %.3f\n",
      scans, points, unconfirmed, outliers, scan_segments, lines, walls, furniture, seconds,
      filter_seconds, segment_seconds, merge_seconds, wall_seconds);
  return text;
}

FloorPlan extractFloorPlan(const std::vector<MapScan>& scans, const slam::ProbabilityGrid* grid,
                           const ExtractionOptions& options, ExtractionReport* report) {
  ExtractionReport r;
  const auto start = Clock::now();
  PointStore store = gatherPoints(scans);
  r.scans = scans.size();
  r.points = store.points.size();
  if (grid && options.dynamic.enabled)
    r.unconfirmed = rejectUnconfirmedReturns(store, *grid, options.dynamic);
  if (options.outliers.enabled) r.outliers = rejectStatisticalOutliers(store, options.outliers);
  r.filter_seconds = since(start);

  auto t = Clock::now();
  const std::vector<ScanSegment> segments = segmentScans(store, options.segments);
  r.scan_segments = segments.size();
  r.segment_seconds = since(t);

  t = Clock::now();
  // Lines are merged across gaps up to twice close_gap: the wall builder then decides, gap by
  // gap, which are doors.
  const std::vector<LineCluster> lines =
      mergeSegments(segments, options.merge, 2.0 * options.walls.close_gap);
  r.lines = lines.size();
  r.merge_seconds = since(t);

  t = Clock::now();
  std::vector<WallCandidate> candidates = buildWalls(lines, segments, store, grid, options.walls);
  joinCorners(candidates, options.corners);
  r.candidates = candidates.size();
  r.furniture = dropSmallGroups(candidates, options.walls.min_group_extent, options.topology);
  if (grid)
    joinHiddenJunctions(candidates, *grid, options.corners, options.walls.min_seen_free,
                        options.topology.corner_tolerance);

  // Ids in a fixed order (by the lower-left end), so that the same input always numbers alike.
  for (auto& c : candidates)
    if (std::tie(c.b.x(), c.b.y()) < std::tie(c.a.x(), c.a.y())) std::swap(c.a, c.b);
  std::sort(candidates.begin(), candidates.end(),
            [](const WallCandidate& x, const WallCandidate& y) {
              return std::tie(x.a.x(), x.a.y(), x.b.x(), x.b.y()) <
                     std::tie(y.a.x(), y.a.y(), y.b.x(), y.b.y());
            });
  FloorPlan plan;
  int id = 1;
  for (const auto& c : candidates) {
    Wall w;
    w.id = id++;
    w.a = c.a;
    w.b = c.b;
    w.height = options.walls.height;
    w.support = c.support;
    w.confidence = confidenceOf(c);
    plan.walls.push_back(w);
  }
  deriveTopology(plan, options.topology);
  r.walls = plan.walls.size();
  r.wall_seconds = since(t);
  r.seconds = since(start);
  if (report) *report = r;
  return plan;
}

}  // namespace cicerone::modeling
