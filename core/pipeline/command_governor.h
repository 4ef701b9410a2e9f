#pragma once

#include "core/sensors/velocity_command.h"

namespace cicerone::pipeline {

/// Limits the robot may never exceed, whoever asks (teleoperation now, FOLLOW later).
struct MotionLimits {
  double max_linear = 0.5;         ///< m/s
  double max_angular = 1.0471976;  ///< rad/s (60 deg/s)
  double max_linear_accel = 0.5;   ///< m/s^2
  double max_angular_accel = 2.0;  ///< rad/s^2
  bool allow_reverse = false;      ///< the laser looks forward: never back into the unseen
  double max_reverse = 0.1;        ///< m/s, when reverse is allowed (teleoperation only)
  /// m/s for a command whose caller knows the way behind is watched and free (FOLLOW backing
  /// away from her, with rear sonars that hear nothing near)
  double max_watched_reverse = 0.25;
  /// m/s^2 when slowing down: a stop (target lost, obstacle) takes 0.17 s from 0.5 m/s, so that
  /// with one scan (0.1 s) to notice the loss the robot stands within 0.3 s.
  double max_linear_decel = 3.0;
};

/// Turns a requested velocity into one that respects speed and acceleration limits, step by
/// step in source time, so that motion is smooth and bounded.
class CommandGovernor {
 public:
  explicit CommandGovernor(MotionLimits limits = {}) : limits_(limits) {}

  /// The command to send at time `t` when `requested` is wanted. `rear_watched`: a sensor
  /// watches the way behind the robot now and hears it free (fresh rear sonars), so it may
  /// reverse slowly.
  sensors::VelocityCommand update(const sensors::VelocityCommand& requested, double t,
                                  bool rear_watched = false);
  /// Sets the output to zero at once (emergency stop); acceleration limits do not apply.
  sensors::VelocityCommand stopNow(double t);

  const sensors::VelocityCommand& current() const { return current_; }
  const MotionLimits& limits() const { return limits_; }
  void setLimits(const MotionLimits& limits) { limits_ = limits; }

 private:
  MotionLimits limits_;
  sensors::VelocityCommand current_;
  bool has_time_ = false;
};

}  // namespace cicerone::pipeline
