#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sensors/timestamp.h"
#include "core/topology/node.h"

namespace cicerone::topology {

/// A place on the path where the robot kept its data while following: the front image, the
/// scan and the pose. R-nodes are put on dump points.
struct DumpPoint {
  int index = 0;
  sensors::Timestamp timestamp = 0.0;
  geometry::Pose2 odometry_pose;  ///< as measured
  Anchor anchor;                  ///< the robot's pose on the SLAM trajectory then
  double path_length = 0.0;       ///< m travelled since the session started, up to here
  /// The pose on the SLAM trajectory (anchor resolved), filled in when R-nodes are planned:
  /// turns are judged on it, since odometry's heading slips in turns.
  std::optional<geometry::Pose2> map_pose;
  /// The data kept here: the scan and the front camera image of that moment (null when there
  /// was none). The image goes (releaseImages) once the R-nodes of its stretch are placed,
  /// unless a node stands here; the session journal keeps every image anyway.
  std::shared_ptr<const sensors::LaserScan> scan;
  std::shared_ptr<const sensors::CameraFrame> image;
};

struct DumpOptions {
  double min_distance = 0.3;  ///< m of travel between dumps
  double min_turn = 0.1745;   ///< rad of turn between dumps (10°)
};

/// Decides where the robot dumps its data: every 0.3 m of travel and every 10° of turn.
class DumpRecorder {
 public:
  explicit DumpRecorder(DumpOptions options = {}) : options_(options) {}

  /// Offers the robot's pose at a time; returns the new dump point when one is due.
  std::optional<DumpPoint> offer(sensors::Timestamp t, const geometry::Pose2& odometry_pose,
                                 const Anchor& anchor = {},
                                 std::shared_ptr<const sensors::LaserScan> scan = nullptr,
                                 std::shared_ptr<const sensors::CameraFrame> image = nullptr);

  /// A dump now, whatever the motion since the last one (a node is being made here).
  DumpPoint dumpNow(sensors::Timestamp t, const geometry::Pose2& odometry_pose,
                    const Anchor& anchor = {},
                    std::shared_ptr<const sensors::LaserScan> scan = nullptr,
                    std::shared_ptr<const sensors::CameraFrame> image = nullptr);
  /// Drops the images of the dumps before `index` (a 640 x 480 image is 0.9 MB, and a tour
  /// dumps every 0.3 m); the nodes placed on them hold their own.
  void releaseImages(int index);

  const std::vector<DumpPoint>& dumps() const { return dumps_; }

 private:
  DumpOptions options_;
  std::vector<DumpPoint> dumps_;
  void measurePath(const geometry::Pose2& pose);

  std::optional<Eigen::Vector2d> counted_from_;  ///< where the path length was last counted to
  double path_length_ = 0.0;
};

}  // namespace cicerone::topology
