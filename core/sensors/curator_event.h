#pragma once

#include <string>

#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// What the curator told the robot, as a message in the stream: the session journal keeps it
/// among the sensor data, so that a replayed session makes the same nodes at the same place.
struct CuratorEvent {
  enum class Kind {
    Follow,            ///< FOLLOW on
    StopFollowing,     ///< FOLLOW off
    SelectTarget,      ///< follow the person `target_id`
    NodeHere,          ///< CREATE-A-NODE-HERE
    NodeThere,         ///< CREATE-A-NODE-THERE
    NodeAtMapPoint,    ///< a node dropped on the map canvas at (x, y)
    Quit,              ///< QUIT: the guidance ends
    EmergencyStop,
    ReleaseEmergencyStop,
    CompleteMap,       ///< revisit the R-nodes for their 8 views (after QUIT)
    StopCompletion,
  };
  Timestamp timestamp = 0.0;  ///< source time when she said it
  Kind kind = Kind::Follow;
  std::string label;
  std::string category;  ///< as topology::nodeCategoryName prints it
  std::string notes;
  double x = 0.0, y = 0.0;  ///< map point (NodeAtMapPoint)
  int target_id = -1;       ///< SelectTarget
};

}  // namespace cicerone::sensors
