#pragma once

#include <string>
#include <vector>

#include "core/export/session_results.h"

namespace cicerone::exporting {

/// The trajectory as CSV: a header "timestamp,x,y,theta", then one line per pose: seconds with
/// 6 decimals (microseconds, as the logs give them), metres with 6, radians with 9.
std::string trajectoryToCsv(const std::vector<TrajectoryPose>& trajectory);

}  // namespace cicerone::exporting
