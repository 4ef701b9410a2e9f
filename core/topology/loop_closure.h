#pragma once

#include <optional>
#include <vector>

#include "core/topology/local_map_matcher.h"
#include "core/topology/map_revision.h"
#include "core/topology/revision_data.h"

namespace cicerone::topology {

struct LoopClosureOptions {
  MapMatchOptions match;
  LikelihoodFieldOptions field;
  /// Floors on each edge's standard deviations (m, rad): a particle cloud that has collapsed
  /// claims more certainty than it has, and would take none of the loop's misclosure.
  double min_sigma_xy = 0.02;
  double min_sigma_theta = 0.005;
};

/// The closing edge of a loop: the second of the two nodes the curator made at the same place
/// (`RevisionData::same_place`) in the first one's frame, matched by their local maps. nullopt
/// when the data has no same-place pair.
std::optional<PoseWithCovariance> matchSamePlace(const RevisionData& data,
                                                 const LoopClosureOptions& options = {});

/// Closes the loop of a revised map (an addition to the paper, which chains only): the path's
/// edges and the closing edge `closure` between `data.same_place` are optimised as a pose
/// graph, the first same-place node held fixed. Returns the optimised node poses.
std::vector<geometry::Pose2> closeLoop(const RevisionData& data, const RevisedMap& revised,
                                       const PoseWithCovariance& closure,
                                       const LoopClosureOptions& options = {});

}  // namespace cicerone::topology
