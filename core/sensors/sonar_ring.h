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

/// A transducer that looks within about 37 deg of straight back: one watches the way behind.
inline bool facesStraightBack(const geometry::Pose2& T_base_sonar) {
  return std::cos(T_base_sonar.theta()) < -0.8;
}

/// A transducer that looks backwards at all (more than about 107 deg off ahead): it hears what
/// a robot backing away would meet.
inline bool looksBackwards(const geometry::Pose2& T_base_sonar) {
  return std::cos(T_base_sonar.theta()) < -0.3;
}

/// Heard at most `max_age` before `t` (either way: a ring stamped a little after a scan).
inline bool isFresh(const SonarRing& ring, double t, double max_age) {
  return std::abs(t - ring.timestamp) <= max_age;
}

/// Whether the ring has a transducer facing straight back: without one, nothing watches the
/// way behind the robot.
inline bool watchesBehind(const SonarRing& ring) {
  for (size_t i = 0; i < ring.T_base_sonar.size() && i < ring.ranges.size(); ++i)
    if (facesStraightBack(ring.T_base_sonar[i])) return true;
  return false;
}

/// The way behind, as the ring hears it: it watches behind, and no backward-looking
/// transducer hears anything within `clearance` (no echo, +inf, is free; NaN is not).
inline bool hearsTheWayBehindFree(const SonarRing& ring, double clearance) {
  if (!watchesBehind(ring)) return false;
  for (size_t i = 0; i < ring.T_base_sonar.size() && i < ring.ranges.size(); ++i)
    if (looksBackwards(ring.T_base_sonar[i]) &&
        (std::isnan(ring.ranges[i]) || ring.ranges[i] < clearance))
      return false;
  return true;
}

}  // namespace cicerone::sensors
