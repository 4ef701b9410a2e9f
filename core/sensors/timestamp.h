#pragma once

namespace cicerone::sensors {

/// The one clock: seconds as a double. For logs it is the ipc_timestamp exactly as written
/// (Unix epoch); for the simulator, seconds since the simulation started.
using Timestamp = double;

}  // namespace cicerone::sensors
