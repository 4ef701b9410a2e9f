#pragma once

#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// What the engine asks the base to do: forward speed (m/s) and turn rate (rad/s, CCW positive).
struct VelocityCommand {
  Timestamp timestamp = 0.0;
  double linear = 0.0;
  double angular = 0.0;
};

}  // namespace cicerone::sensors
