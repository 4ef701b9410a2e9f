#pragma once

#include <cmath>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// Ranges of a ring of sonars (Pioneer-style), each with its pose in the base frame.
struct SonarRing {
  Timestamp timestamp = 0.0;
  std::vector<geometry::Pose2> T_base_sonar;
  std::vector<float> ranges;  ///< metres; non-finite = no echo
  float max_range = 5.0f;
};

/// Whether the ring has a transducer looking backwards (within about 37 deg of straight back):
/// without one, nothing watches the way behind the robot.
inline bool watchesBehind(const SonarRing& ring) {
  for (size_t i = 0; i < ring.T_base_sonar.size() && i < ring.ranges.size(); ++i)
    if (std::cos(ring.T_base_sonar[i].theta()) < -0.8) return true;
  return false;
}

}  // namespace cicerone::sensors
