#pragma once

#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// Inclinometer reading of the base (radians).
struct Inclination {
  Timestamp timestamp = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
};

}  // namespace cicerone::sensors
