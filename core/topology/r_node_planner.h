#pragma once

#include <functional>
#include <optional>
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
/// `path` holds the dump points from the previous node (first) to the new node (last). Turns
/// are judged on the dumps' map poses when they have them (resolveMapPoses), else on odometry.
/// Returns indices into `path` of the R-nodes, in path order, never the first or the last.
/// A stretch shorter than 2 m gets no node; a stretch of 3–4 m cannot be split into parts of
/// 2–3 m, and is split into the parts closest to that range.
std::vector<int> placeRobotNodes(const std::vector<DumpPoint>& path, const RNodeOptions& options = {});

/// Fills every dump's map_pose from `pose_at` (the SLAM trajectory): the anchor resolved where
/// its key is on the trajectory, else the nearest resolved dump's map pose moved by odometry
/// from there (the newest dumps hang on nodes SLAM has not published yet). Nothing when no
/// anchor resolves.
void resolveMapPoses(std::vector<DumpPoint>& path, const std::function<std::optional<geometry::Pose2>(int key)>& pose_at);

/// The turn points alone (indices into `path`), for tests and the report.
std::vector<int> findTurns(const std::vector<DumpPoint>& path, const RNodeOptions& options = {});

/// How many equal parts a stretch of `length` m is split into.
int partsFor(double length, const RNodeOptions& options = {});

}  // namespace cicerone::topology
