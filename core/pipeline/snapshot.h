#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/people/follow_state.h"
#include "core/people/people_frame.h"
#include "core/pipeline/chunked_log.h"
#include "core/pipeline/completion_status.h"
#include "core/sensors/message.h"
#include "core/sensors/velocity_command.h"

namespace cicerone::topology {
class HybridMap;  // core/topology/hybrid_map.h
}
namespace cicerone::slam {
struct SlamMapView;  // core/slam/slam_map_view.h
}

namespace cicerone::pipeline {

/// Counters of one kind of message.
struct TopicStats {
  std::string name;
  unsigned long long count = 0;
  double rate_hz = 0.0;  ///< in source time: what the sensor delivers
};

/// Counters of one worker's input queue.
struct QueueStats {
  std::string name;
  std::size_t depth = 0;
  std::size_t capacity = 0;
  unsigned long long pushed = 0;
  unsigned long long dropped = 0;
};

struct EngineStats {
  std::vector<TopicStats> topics;
  std::vector<QueueStats> queues;
  unsigned long long messages = 0;
  unsigned long long invalid_messages = 0;  ///< rejected on entry (NaN poses, time jumps, ...)
  double wall_seconds = 0.0;                ///< since start
};

/// What the views see: an immutable picture of the engine at one moment. Shared by pointer;
/// nothing in it changes after it is published.
struct Snapshot {
  std::uint64_t sequence = 0;
  double source_time = 0.0;
  std::shared_ptr<const sensors::LaserScan> scan;
  std::shared_ptr<const sensors::CameraFrame> camera;
  std::optional<sensors::Odometry> odometry;
  std::optional<sensors::GroundTruth> ground_truth;
  std::optional<sensors::Inclination> inclination;
  /// Odometry pose of the base (T_odom_base), latest known.
  geometry::Pose2 odometry_pose;
  ChunkedLog<geometry::Pose2>::View trajectory;        ///< odom frame
  ChunkedLog<Eigen::Vector2f>::View map_points;        ///< odom frame, thinned
  std::shared_ptr<const slam::SlamMapView> slam;       ///< live SLAM map, when it runs
  std::shared_ptr<const topology::HybridMap> topology; ///< the guided session's nodes
  sensors::VelocityCommand command;                    ///< last command sent to the base
  std::shared_ptr<const people::PeopleFrame> people;   ///< legs and people of the newest scan
  CompletionStatus completion;                         ///< map completion, when under way
  people::FollowStatus follow;                         ///< what FOLLOW is doing
  EngineStats stats;
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace cicerone::pipeline
