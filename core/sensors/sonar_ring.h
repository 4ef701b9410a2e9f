#pragma once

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

}  // namespace cicerone::sensors
