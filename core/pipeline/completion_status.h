#pragma once

#include <string>

namespace cicerone::pipeline {

/// Map completion as the engine is carrying it out: the robot drives back to the R-nodes that
/// lack their 8 views, looks around at each, and the node hangs on where it arrived.
struct CompletionStatus {
  enum class Phase { Off, Planning, Driving, Blocked, LookingAround, Done, Stopped };
  Phase phase = Phase::Off;
  int stops = 0;     ///< R-nodes in the plan
  int stop = 0;      ///< the one under way, 1-based (0: none)
  int node_id = 0;   ///< its node
  int visited = 0;   ///< stops reached and looked around at
  int skipped = 0;   ///< stops given up (blocked for too long)
  int off_grid = 0;  ///< legs the map had no way for: they follow the driven path instead
  double planned_length = 0.0;  ///< m, the whole drive as planned
  std::string message;          ///< why it stopped or ended, for the curator
  bool active() const {
    return phase == Phase::Planning || phase == Phase::Driving || phase == Phase::Blocked ||
           phase == Phase::LookingAround;
  }
};

const char* completionPhaseName(CompletionStatus::Phase phase);

}  // namespace cicerone::pipeline
