#pragma once

namespace cicerone::people {

/// What FOLLOW is doing; shown in the GUI at all times.
enum class FollowState {
  Off,            ///< not asked to follow
  Searching,      ///< asked to follow, no target chosen yet
  Following,      ///< target seen, driving after her
  Waiting,        ///< target lost: stopped, waiting for the same identity to come back
  ObstacleStop,   ///< something entered the safety radius: stopped
  EmergencyStop,  ///< the emergency stop is engaged (it has priority over everything)
};

inline const char* followStateName(FollowState s) {
  switch (s) {
    case FollowState::Off:
      return "off";
    case FollowState::Searching:
      return "searching";
    case FollowState::Following:
      return "following";
    case FollowState::Waiting:
      return "waiting";
    case FollowState::ObstacleStop:
      return "stopped by obstacle";
    case FollowState::EmergencyStop:
      return "emergency stop";
  }
  return "?";
}

/// The follow state with the numbers behind it.
struct FollowStatus {
  FollowState state = FollowState::Off;
  int target_id = 0;            ///< 0: none
  double distance = 0.0;        ///< m from the base centre to the target
  double bearing = 0.0;         ///< rad, target direction in the base frame
  double clearance = 0.0;       ///< m, nearest laser/sonar return from the base centre
  int losses = 0;               ///< times the target was lost
  double last_stop_time = 0.0;  ///< s from the last loss until the commanded speed was zero
  double max_stop_time = 0.0;   ///< s, the worst of those
  /// Following, but heading for the free gap round something (a door jamb) that stands between
  /// the robot and her trail, not straight at it.
  bool detouring = false;
  /// Waiting, and turning in place towards where she was last seen (speed 0).
  bool turning_to_last_seen = false;
  /// Waiting, and creeping along her trail towards where she was last seen (≤ 0.15 m/s).
  bool creeping_along_trail = false;
  /// Following, and backing away from her (she came too near; the sonars watch behind).
  bool backing_off = false;
};

}  // namespace cicerone::people
