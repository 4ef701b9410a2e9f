#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/people/leg_detector.h"
#include "core/sensors/laser_scan.h"
#include "core/slam/active_submaps.h"
#include "core/slam/ceres_scan_matcher.h"
#include "core/slam/correlative_scan_matcher.h"
#include "core/slam/scan_filter.h"

namespace cicerone::slam {

/// What local SLAM made of one scan.
struct LocalSlamResult {
  sensors::Timestamp time = 0.0;
  geometry::Pose2 local_pose;  ///< T_local_base
  bool matched = false;        ///< false: too few points or no map yet, the pose is predicted
  double score = 0.0;          ///< mean grid probability at the matched points
  /// Set when the scan passed the motion filter and was inserted: it becomes a pose-graph node.
  bool inserted = false;
  RangeData range_data;  ///< base frame: voxel-filtered returns, and misses (only when inserted)
  std::vector<std::shared_ptr<const Submap>> insertion_submaps;
  std::shared_ptr<const Submap> finished_submap;  ///< finished by this insertion, if any
};

struct LocalSlamStats {
  std::size_t scans = 0;
  std::size_t empty_scans = 0;       ///< fewer than ScanFilterOptions::min_points returns
  std::size_t time_backwards = 0;    ///< earlier than the scan before: matched, never inserted
  std::size_t odometry_jumps = 0;    ///< implausible odometry step that matching rejected
  std::size_t nodes = 0;
  std::size_t submaps = 0;
  ScanInputStats input;
};

/// Scan-to-submap tracking (the "frontend"): predict the pose from odometry, correlative search
/// then Ceres refinement against the active submap, insert into the active submaps when the
/// robot has moved enough. Single-threaded; one instance per trajectory.
class LocalSlam {
 public:
  explicit LocalSlam(const SlamOptions& options);

  LocalSlamResult addScan(const sensors::LaserScan& scan);

  const LocalSlamStats& stats() const { return stats_; }
  const ActiveSubmaps& activeSubmaps() const { return submaps_; }

 private:
  /// The odometry prediction; `suspect` is set when the odometry step is implausible.
  geometry::Pose2 predict(const sensors::LaserScan& scan, bool& suspect);
  bool motionFilterAccepts(sensors::Timestamp time, const geometry::Pose2& pose) const;
  /// Zero matching weight for the returns of leg-shaped intervals (and one beam either side)
  /// that `grid` does not hold as occupied at the predicted pose. `return_beams`: the beam of
  /// each of data.returns.
  void ignoreLegs(const sensors::LaserScan& scan, const RangeData& data,
                  const std::vector<int>& return_beams, const ProbabilityGrid& grid,
                  const geometry::Pose2& predicted, std::vector<float>& weights);

  SlamOptions options_;
  ActiveSubmaps submaps_;
  CorrelativeScanMatcher correlative_;
  CeresScanMatcher ceres_;
  people::LegDetector leg_detector_;
  std::vector<people::LegCandidate> legs_;  ///< reused
  std::vector<int> leg_beams_;              ///< reused: candidate of each beam, or -1
  LocalSlamStats stats_;
  std::optional<sensors::Timestamp> last_time_;
  std::optional<geometry::Pose2> last_odometry_;
  geometry::Pose2 last_pose_;
  std::optional<sensors::Timestamp> last_insert_time_;
  geometry::Pose2 last_insert_pose_;
};

}  // namespace cicerone::slam
