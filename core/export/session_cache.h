#pragma once

#include <cstdint>

#include "core/common/result.h"
#include "core/export/session_results.h"
#include "core/io/session_store.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::exporting {

/// The results as the views saw them last, from live SLAM: the trajectory with its scan times
/// and one occupancy image of every submap (finished or not).
SessionResults resultsFromSlam(const slam::SlamMapView& slam);
/// Only the optimised trajectory of resultsFromSlam (no occupancy image is composited).
std::vector<TrajectoryPose> trajectoryFromSlam(const slam::SlamMapView& slam);

/// Keeps the results in the session (tables `results`: trajectory, occupancy, plan, topology),
/// marked with how much of the journal they cover, so that reopening shows them at once.
Status saveResults(io::SessionStore& store, const SessionResults& results, std::int64_t journal_seq);

/// A floor plan computed from the session, cached with the trajectory it was extracted from
/// when that is not the live map's (empty: it was): each belongs to the other, so a plan saved
/// without one clears the previous plan's.
Status saveComputedPlan(io::SessionStore& store, const modeling::FloorPlan& plan,
                        const std::vector<TrajectoryPose>& refined_trajectory, std::int64_t journal_seq);

/// What the session has cached (empty parts where nothing was saved); a garbled result is an
/// Error that names the file and the result. `journal_seq` is set to the oldest coverage.
Result<SessionResults> loadResults(const io::SessionStore& store, std::int64_t* journal_seq = nullptr);

/// Puts the curator's corrections in force (the session's undo history) on top of cached or
/// rebuilt results: the hybrid map and the floor plan as she left them.
Status applyCuratorEdits(const io::SessionStore& store, SessionResults& results);

}  // namespace cicerone::exporting
