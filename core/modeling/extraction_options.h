#pragma once

#include <string>

#include "core/modeling/floor_plan.h"
#include "core/modeling/map_scan.h"

namespace cicerone::modeling {

/// Returns that the map does not confirm: a return is kept only if the occupancy grid holds a
/// cell at least this sure of being occupied within `window` cells of it. A person walking by
/// leaves one hit per cell, and the beams that later pass through clear it; a wall is hit again
/// and again. Only used when the extraction is given a grid.
struct DynamicFilterOptions {
  bool enabled = true;
  float min_probability = 0.65f;
  int window = 1;  ///< cells around the return's own cell (1: a 3 x 3 block)
};

/// Statistical outlier removal: points (thinned to one per voxel) whose mean distance to their
/// k nearest neighbours is more than `sigma` standard deviations above the mean of all points.
struct OutlierOptions {
  bool enabled = true;
  int neighbours = 8;
  /// 2 lost sparse stretches of walls seen at grazing angles (museum: 0.2 % of wall length).
  double sigma = 3.0;
  double voxel = 0.02;  ///< m
};

/// Split-and-merge of each scan's ordered returns.
struct ScanSegmentOptions {
  /// Neighbouring returns farther apart than an adaptive threshold start a new run (Borges and
  /// Aldon's breakpoint rule): the gap a surface at `break_angle` to the beam leaves, plus noise.
  double break_angle = 0.175;    ///< rad (10 degrees)
  double break_noise = 0.03;     ///< m
  double split_distance = 0.04;  ///< m: a run is split where a return is this far from its chord
  double max_rms = 0.02;         ///< m: looser pieces are not walls (people, plants, clutter)
  int min_points = 6;
  double min_length = 0.25;  ///< m
};

/// Joining the pieces of all scans into lines, and lines into walls.
struct MergeOptions {
  double max_angle = 0.052;  ///< rad (3 degrees) between the two directions
  double max_offset = 0.06;  ///< m, distance of a piece's ends from the line
  double max_gap = 0.3;      ///< m along the line between a piece and the line it joins
};

struct WallOptions {
  /// Gaps in a wall shorter than this are closed (occlusions, a person in the way, a frame);
  /// wider ones stay open: doors.
  double close_gap = 0.7;  ///< m
  /// With a grid: a wider gap stays open only if at least this fraction of it was seen free (a
  /// door the robot saw through); gaps that were never seen through are occlusions and closed.
  double min_seen_free = 0.5;
  double inlier_distance = 0.05;  ///< m from the line: points that the final refit uses
  double coverage_bin = 0.05;     ///< m: resolution of the observed parts along a wall
  int min_support = 30;           ///< points
  int min_scans = 3;              ///< seen in at least this many scans (moving things are not)
  double min_length = 0.3;        ///< m
  /// Groups of walls joined at corners whose bounding box has a diagonal shorter than this are
  /// furniture (tables, pedestals, benches), not part of the building.
  double min_group_extent = 2.0;  ///< m
  double height = 3.0;            ///< m, the height every computed wall gets
};

/// Ends of two walls are moved to their lines' intersection (L), or one end onto the other wall
/// (T), if they are that close to it.
struct CornerOptions {
  double max_extension = 0.35;  ///< m an end may move
  double min_angle = 0.52;      ///< rad (30 degrees) between the walls
  /// Given a grid, a loose end may move this far outwards onto another wall where the stretch
  /// was never seen free (joinHiddenJunctions). Narrower than a door (walls.close_gap): a wider
  /// unseen gap may be a door the robot never looked through.
  double max_unseen_extension = 0.65;  ///< m
};

struct ExtractionOptions {
  ScanSelectionOptions selection;
  DynamicFilterOptions dynamic;
  OutlierOptions outliers;
  ScanSegmentOptions segments;
  MergeOptions merge;
  WallOptions walls;
  CornerOptions corners;
  TopologyOptions topology;
};

}  // namespace cicerone::modeling

namespace cicerone::modeling {

/// Every option as "key = value" lines (keys like walls.close_gap), for reports and reruns.
std::string toString(const ExtractionOptions& options);
/// Sets one option by key from text; false for an unknown key or a bad value.
bool setOption(ExtractionOptions& options, const std::string& key, const std::string& value);

}  // namespace cicerone::modeling
