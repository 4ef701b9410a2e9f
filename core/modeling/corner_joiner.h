#pragma once

#include <vector>

#include "core/modeling/extraction_options.h"
#include "core/modeling/wall_builder.h"
#include "core/slam/probability_grid.h"

namespace cicerone::modeling {

/// Joins walls at corners: where the lines of two walls (at least min_angle apart) cross within
/// max_extension of an end of each, both ends move to the crossing (an L, extended or trimmed);
/// where the crossing is within max_extension of one wall's end and on the other wall, that end
/// moves onto it (a T). The smallest moves are made first, each end moves at most once. Walls
/// keep their lines: an end only slides along its own wall.
void joinCorners(std::vector<WallCandidate>& walls, const CornerOptions& options);

/// The second pass, after furniture is gone: an end not yet at a corner may also move up to
/// max_unseen_extension outwards onto another wall's line (an L or a T) when the grid never saw
/// the stretch it crosses as free (less than `min_seen_free` of it): the hidden last part of a
/// wall, as where a room wall meets the corridor wall behind it. A stretch seen through is a
/// passage and stays open.
void joinHiddenJunctions(std::vector<WallCandidate>& walls, const slam::ProbabilityGrid& grid,
                         const CornerOptions& options, double min_seen_free,
                         double corner_tolerance);

/// Drops groups of walls joined at their ends (within topology.corner_tolerance) whose bounding
/// box has a diagonal shorter than `min_extent`: furniture, not the building. A wall of such a
/// group is kept if it continues a wall of a larger group (collinear as openings are, within
/// topology.max_opening_width along it): a piece of a wall seen only in part, not a table.
/// Returns how many walls went.
std::size_t dropSmallGroups(std::vector<WallCandidate>& walls, double min_extent,
                            const TopologyOptions& topology);

}  // namespace cicerone::modeling
