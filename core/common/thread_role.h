#pragma once

namespace cicerone::threads {

/// What a worker thread does, which sets how it competes for the CPU. On a laptop with two
/// cores the GUI thread, the safety loop and the sensors must win against mapping work.
enum class Role {
  Safety,      ///< tracking, follow control, the watchdog: normal priority
  Sensor,      ///< drivers delivering data in real time: normal priority
  Mapping,     ///< SLAM and snapshot building: yields to the above
  Background,  ///< map compositing and other work nobody waits for
};

/// Names the calling thread (seen by top, perf and gdb) and lowers its priority for its role.
/// Best effort: does nothing where the system does not allow it.
void setCurrentThreadRole(Role role, const char* name);

/// The nice increment a role gets (0 for Safety and Sensor).
int niceIncrementFor(Role role);

}  // namespace cicerone::threads
