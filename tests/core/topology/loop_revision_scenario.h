#pragma once

// The map-revision benchmark's data: the robot drives the 17 x 10 m corridor loop of
// resources/worlds/loop.json once in the simulator, dumping its odometry and scan every 0.3 m
// and 10°, looking around at a U-node at the start and at each corner (the last one is where it
// started, as in the paper's experiment), with R-nodes placed by the session's own rules.
// Shared by the topology tests and bench_ham_revision.

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/topology/revision_data.h"

namespace cicerone::topology::testing {

struct LoopScenarioOptions {
  std::uint64_t seed = 1;    ///< the simulator's (odometry slip, lidar noise)
  double speed = 0.4;        ///< m/s along the corridors
  int dump_scan_stride = 2;  ///< the dumps keep every 2nd beam (1°)
  /// m; returns farther than this are dropped from dumps and local maps (0: the lidar's 80 m),
  /// to see the revision with a short-sighted sensor like the paper's stereo camera.
  double observation_range = 0.0;
};

struct LoopScenario {
  RevisionData data;
  std::vector<geometry::Pose2> step_truth;  ///< the simulator's true base pose at each dump
  double path_length = 0.0;                 ///< m, as the odometry measured it
};

/// Runs the simulator; throws std::runtime_error if the world does not load or the robot does
/// not get round the loop.
LoopScenario runLoopScenario(const LoopScenarioOptions& options = {});

/// The true poses of the data's nodes.
std::vector<geometry::Pose2> nodeTruth(const LoopScenario& scenario);

struct NodeErrors {
  double mean_position = 0.0;  ///< m
  double mean_rotation = 0.0;  ///< rad
  double max_position = 0.0;
  double max_rotation = 0.0;
};

/// Errors of estimated node poses against the truth, both taken relative to their first node
/// (the map's origin, exact by construction, so it is left out of the means).
NodeErrors nodeErrors(const std::vector<geometry::Pose2>& estimate,
                      const std::vector<geometry::Pose2>& truth);

}  // namespace cicerone::topology::testing
