#pragma once

#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct HeadingRefinerOptions {
  double search = 0.04;      ///< rad either side of odometry's heading that are tried
  double step = 0.001;       ///< rad between tried headings
  double max_range = 10.0;   ///< m; farther returns carry little and are often max-range
  double outlier = 0.15;     ///< m; a range difference beyond this is a moving person or a gap
  int beam_stride = 2;       ///< every n-th beam is compared (speed)
  int min_matches = 60;      ///< beams that must overlap for a correction to be trusted
  double still_motion = 1e-5;  ///< m or rad of odometry motion below which the robot stands
};

/// Wheel odometry slips while the robot turns: a few hundredths of a radian in half a second
/// is enough to make a table leg 5 m away seem to walk at a leg's speed. This corrects the
/// heading of each scan's laser pose by aligning the scan with the previous one (the range
/// profile, shifted by the candidate rotation; translation stays odometry's), so the tracker's
/// odom frame stays locally rigid. A robot standing still keeps odometry's pose.
class HeadingRefiner {
 public:
  explicit HeadingRefiner(HeadingRefinerOptions options = {}) : options_(options) {}

  /// The refined pose of this scan's laser, from odometry's `T_odom_laser`.
  geometry::Pose2 refine(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser);
  void reset() { has_previous_ = false; }
  /// Heading correction applied to the last scan, relative to odometry's motion (rad).
  double lastCorrection() const { return last_correction_; }

 private:
  double cost(double delta, int& matches) const;

  HeadingRefinerOptions options_;
  bool has_previous_ = false;
  std::vector<float> previous_ranges_;
  float previous_angle_min_ = 0.0f, previous_increment_ = 0.0f;
  geometry::Pose2 previous_odometry_, previous_refined_;
  // The current scan's returns in the previous laser frame (odometry's motion): bearing, range.
  std::vector<double> bearings_, ranges_;
  double last_correction_ = 0.0;
};

}  // namespace cicerone::people
