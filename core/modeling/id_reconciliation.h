#pragma once

#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

/// When two walls of consecutive runs are taken for the same wall.
struct ReconcileOptions {
  double max_angle = 0.175;  ///< rad (10 degrees) between their directions
  double max_offset = 0.25;  ///< m, distance of the new wall's ends from the old wall's line
  double min_overlap = 0.3;  ///< overlap along the line / length of the shorter wall
};

/// Gives the walls of a new extraction the ids of the walls they replace, so that the curator's
/// edits (which name walls by id) land on the same walls after a re-run.
///
/// Each new wall is compared with each old computed wall (ids < kFirstEditId; walls that edits
/// created are not in a computed plan): nearly parallel, the new wall's ends near the old line,
/// and overlapping along it. Pairs are taken greedily by overlap length, longest first, one to
/// one, so a wall that the new run splits in two keeps its id on the longer part. A matched new
/// wall is also turned to run the same way as the old one, so that "end A" stays the same end.
/// New walls that match nothing get fresh ids above every old id. Corners and openings are
/// derived again. Returns the number of walls that kept an old id.
int reconcileIds(const FloorPlan& old_plan, FloorPlan& new_plan,
                 const ReconcileOptions& options = {}, const TopologyOptions& topology = {});

}  // namespace cicerone::modeling
