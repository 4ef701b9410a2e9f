#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/session_results.h"
#include "core/io/session_store.h"
#include "core/pipeline/engine.h"

namespace cicerone::pipeline {

struct RebuildOptions {
  EngineOptions engine;  ///< slam_enabled is forced on: the map is what is rebuilt
  /// Called now and then with the fraction of the journal played; returning false cancels.
  std::function<bool(double fraction)> progress;
};

struct RebuiltSession {
  exporting::SessionResults results;  ///< trajectory, occupancy, topology (no plan: see floorplan)
  std::shared_ptr<const slam::SlamMapView> slam;
  std::shared_ptr<const topology::HybridMap> computed_topology;  ///< without the curator's edits
  std::vector<std::string> issues;  ///< records that could not be decoded (skipped), by place
  std::vector<std::string> guidance;  ///< what the guided session said (a refused command)
  std::int64_t records = 0;         ///< played
  bool cancelled = false;
};

/// Plays a session's journal through a fresh engine with SLAM, as the session was recorded
/// (the curator's commands among the data), and returns what it computed. The journal is only
/// read. A damaged record is skipped and named in `issues`; what came before it counts.
Result<RebuiltSession> rebuildFromJournal(const io::SessionStore& store, const RebuildOptions& options = {});

}  // namespace cicerone::pipeline
