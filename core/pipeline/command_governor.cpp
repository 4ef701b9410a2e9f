#include "core/pipeline/command_governor.h"

#include <algorithm>
#include <cmath>

namespace cicerone::pipeline {
namespace {

double approach(double from, double to, double max_step) {
  const double d = std::clamp(to - from, -max_step, max_step);
  return from + d;
}

}  // namespace

sensors::VelocityCommand CommandGovernor::update(const sensors::VelocityCommand& requested,
                                                 double t, bool rear_watched) {
  double dt = has_time_ ? t - current_.timestamp : 0.0;
  // Time going backwards or a long gap (source paused): do not allow a jump.
  if (dt < 0.0 || dt > 0.5) dt = 0.0;
  has_time_ = true;
  double reverse = limits_.allow_reverse ? limits_.max_reverse : 0.0;
  if (rear_watched) reverse = std::max(reverse, limits_.max_watched_reverse);
  const double min_linear = -reverse;
  const double want_v = std::isfinite(requested.linear)
                            ? std::clamp(requested.linear, min_linear, limits_.max_linear)
                            : 0.0;
  const double want_w = std::isfinite(requested.angular)
                            ? std::clamp(requested.angular, -limits_.max_angular, limits_.max_angular)
                            : 0.0;
  const bool slowing = std::abs(want_v) < std::abs(current_.linear) || want_v * current_.linear < 0;
  current_.linear = approach(current_.linear, want_v,
                             (slowing ? std::max(limits_.max_linear_decel, limits_.max_linear_accel)
                                      : limits_.max_linear_accel) * dt);
  current_.angular = approach(current_.angular, want_w, limits_.max_angular_accel * dt);
  current_.timestamp = t;
  return current_;
}

sensors::VelocityCommand CommandGovernor::stopNow(double t) {
  current_ = {t, 0.0, 0.0};
  has_time_ = true;
  return current_;
}

}  // namespace cicerone::pipeline
