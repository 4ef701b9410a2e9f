#pragma once

#include <vector>

#include "core/topology/dump_recorder.h"

namespace cicerone::topology {

struct RNodeOptions {
  double min_spacing = 2.0;     ///< m along the path between consecutive nodes
  double max_spacing = 3.0;     ///< m
  double turn_angle = 0.349;    ///< rad (20°): a turn sharper than this gets a node
  double turn_window = 1.0;     ///< m of path before and after a dump to judge its turn
};

/// Where the robot puts its R-nodes on the path from the previous node to a new one (Human
/// Augmented Mapping): one at every turn sharper than 20°, then the stretches between nodes
/// divided equally so that consecutive nodes are 2–3 m apart.
///
/// `path` holds the dump points from the previous node (first) to the new node (last).
/// Returns indices into `path` of the R-nodes, in path order, never the first or the last.
/// A stretch shorter than 2 m gets no node; a stretch of 3–4 m cannot be split into parts of
/// 2–3 m, and is split into the parts closest to that range.
std::vector<int> placeRobotNodes(const std::vector<DumpPoint>& path, const RNodeOptions& options = {});

/// The turn points alone (indices into `path`), for tests and the report.
std::vector<int> findTurns(const std::vector<DumpPoint>& path, const RNodeOptions& options = {});

/// How many equal parts a stretch of `length` m is split into.
int partsFor(double length, const RNodeOptions& options = {});

}  // namespace cicerone::topology
