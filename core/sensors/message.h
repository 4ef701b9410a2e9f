#pragma once

#include <variant>

#include "core/sensors/camera_frame.h"
#include "core/sensors/curator_event.h"
#include "core/sensors/ground_truth.h"
#include "core/sensors/inclination.h"
#include "core/sensors/laser_scan.h"
#include "core/sensors/odometry.h"
#include "core/sensors/sonar_ring.h"

namespace cicerone::sensors {

/// Everything a data source can produce, through one interface for simulator, logs and devices.
/// CuratorEvent is not sensed but said; it travels with the data so that the journal keeps it.
using Message =
    std::variant<LaserScan, Odometry, CameraFrame, Inclination, SonarRing, GroundTruth, CuratorEvent>;

inline Timestamp timestampOf(const Message& m) {
  return std::visit([](const auto& v) { return v.timestamp; }, m);
}

}  // namespace cicerone::sensors
