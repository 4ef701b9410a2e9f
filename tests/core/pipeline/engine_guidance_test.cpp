// The curator's guidance through the engine: nodes made on the next scan, placed where the
// robot was on the SLAM map, R-nodes along the way, QUIT ends it.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "core/pipeline/engine.h"
#include "core/pipeline/guidance_worker.h"
#include "core/topology/hybrid_map.h"
#include "../slam/synthetic_world.h"

using namespace cicerone;

namespace {

/// The scan the robot takes at `truth` (step `step`), with odometry exact from `start`.
void pushScan(pipeline::Engine& engine, const std::vector<slam::synthetic::Wall>& room,
              const geometry::Pose2& start, const geometry::Pose2& truth, int step) {
  sensors::LaserScan scan = slam::synthetic::simulateScan(room, truth);
  scan.timestamp = 10.0 + 0.1 * step;
  scan.has_odometry_pose = true;
  scan.odometry_pose = start.between(truth);
  engine.push(std::move(scan));
}

struct Drive {
  pipeline::Engine& engine;
  geometry::Pose2 start{1.5, 1.5, 0.0};
  std::vector<slam::synthetic::Wall> room = slam::synthetic::roomWalls();
  int step = 0;

  /// The robot's true pose after i steps: 3 cm forward per scan, perfectly straight (that once
  /// froze live SLAM at the origin: SlamStraightStart), then a turn of 90° to the left.
  geometry::Pose2 truth(int i) const {
    const int straight = 100;
    if (i <= straight) return start * geometry::Pose2(0.03 * i, 0.0, 0.0);
    return start * geometry::Pose2(0.03 * straight, 0.0, 0.0) *
           geometry::Pose2(0.0, 0.0, std::min(0.05 * (i - straight), M_PI / 2)) *
           geometry::Pose2(i - straight > 32 ? 0.03 * (i - straight - 32) : 0.0, 0.0, 0.0);
  }
  void scans(int n) {
    for (int k = 0; k < n; ++k, ++step) pushScan(engine, room, start, truth(step), step);
    engine.flush();
  }
};

/// SLAM in lock-step, as the simulator runs it (no optimisation requested when idle), and no
/// look-around: the optimisation counts below change only when something asks for one.
pipeline::EngineOptions lockStepSlam() {
  pipeline::EngineOptions options;
  options.slam_enabled = true;
  options.slam.repeatable_live = true;
  options.look_around = false;
  return options;
}

std::size_t optimisations(const pipeline::Engine& engine) {
  return engine.latestSnapshot()->slam->graph.optimizations;
}

pipeline::GuidanceWorker::Command there(const std::string& label) {
  pipeline::GuidanceWorker::Command c;
  c.where = pipeline::GuidanceWorker::Where::There;
  c.label = label;
  c.category = topology::NodeCategory::Room;
  return c;
}

}  // namespace

TEST(EngineGuidance, NodesLandWhereTheRobotWasOnTheMap) {
  pipeline::EngineOptions options;
  options.slam_enabled = true;
  // The scans here drive on whatever the engine commands: no look-around (LookAroundE2e has one).
  options.look_around = false;
  pipeline::Engine engine(options);
  engine.start();
  Drive drive{engine};
  drive.scans(5);
  engine.requestNode(there("start"));
  drive.scans(130);  // 3 m straight, a 90° turn, and a little on
  engine.requestNode(there("corner"));
  drive.scans(20);
  // HERE without anyone followed is refused, with a reason.
  pipeline::GuidanceWorker::Command here;
  here.where = pipeline::GuidanceWorker::Where::Here;
  engine.requestNode(here);
  drive.scans(3);
  const auto messages = engine.takeGuidanceMessages();
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("HERE"), std::string::npos);
  engine.quitGuidance();
  drive.scans(2);
  engine.requestNode(there("too late"));
  drive.scans(40);  // let the SLAM view catch up
  const auto map = engine.topology();
  ASSERT_TRUE(map);
  const topology::Node* corner = nullptr;
  int users = 0, robots = 0;
  for (const auto& n : map->nodes()) {
    (n.type == topology::NodeType::User ? users : robots)++;
    if (n.label == "corner") corner = &n;
  }
  EXPECT_EQ(users, 2);
  EXPECT_GE(robots, 1);  // 3 m + the turn: at least the turn gets one
  ASSERT_NE(corner, nullptr);
  // The map frame is the odometry frame at the start: the corner node is where the robot was
  // when it was asked, within the SLAM error.
  const geometry::Pose2 expected = drive.start.between(drive.truth(135));
  EXPECT_LT(corner->pose.distanceTo(expected), 0.05)
      << "corner at " << corner->pose.x() << ", " << corner->pose.y() << " key " << corner->anchor.key
      << " expected " << expected.x() << ", " << expected.y();
  EXPECT_EQ(engine.latestSnapshot()->topology, map);
  engine.stop();
}

// QUIT ends the mapping for now: the closures found since the last optimisation point must not
// wait for nodes that may never come, so the engine asks SLAM for one optimisation to
// convergence (LiveSlam.AFullOptimisationAppliesTheClosuresFoundSinceTheLastOptimisationPoint
// shows what it corrects). Once per new stretch of trajectory.
TEST(EngineGuidance, QuitOptimisesTheMapToConvergenceOnce) {
  pipeline::Engine engine(lockStepSlam());
  engine.start();
  Drive drive{engine};
  drive.scans(135);
  const std::size_t before = optimisations(engine);
  engine.flush();
  EXPECT_EQ(optimisations(engine), before) << "nothing asked for";
  engine.quitGuidance();
  engine.flush();  // waits for it
  EXPECT_EQ(optimisations(engine), before + 1);
  engine.flush();
  EXPECT_EQ(optimisations(engine), before + 1) << "asked once";
  engine.stop();
}

TEST(EngineGuidance, MapCompletionComesAfterQuitDrivesAloneAndStopsForTheEmergencyStop) {
  pipeline::EngineOptions options;
  options.slam_enabled = true;
  options.look_around = false;
  pipeline::Engine engine(options);
  std::mutex mutex;
  std::vector<sensors::VelocityCommand> commands;
  engine.setCommandListener([&](const sensors::VelocityCommand& c) {
    std::lock_guard lock(mutex);
    commands.push_back(c);
  });
  engine.start();
  Drive drive{engine};
  drive.scans(5);
  engine.requestNode(there("start"));
  drive.scans(130);
  engine.requestNode(there("corner"));  // R-nodes are placed on the 3 m between the two
  drive.scans(20);
  engine.startCompletion();
  drive.scans(2);
  auto messages = engine.takeGuidanceMessages();
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("after QUIT"), std::string::npos);
  EXPECT_EQ(engine.completionStatus().phase, pipeline::CompletionStatus::Phase::Off);

  engine.quitGuidance();
  drive.scans(40);
  engine.startCompletion();
  EXPECT_EQ(engine.completionStatus().phase, pipeline::CompletionStatus::Phase::Planning);
  // Planned at the next scan, on the mapping thread; the control thread drives it after.
  drive.scans(1);
  for (int k = 0; k < 200 && engine.completionStatus().phase == pipeline::CompletionStatus::Phase::Planning; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  drive.scans(10);
  auto status = engine.completionStatus();
  int r_nodes = 0;
  for (const auto& n : engine.topology()->nodes()) r_nodes += n.type == topology::NodeType::Robot;
  ASSERT_GT(r_nodes, 0);
  EXPECT_EQ(status.stops, r_nodes) << "every R-node, none of the two U-nodes";
  EXPECT_TRUE(status.phase == pipeline::CompletionStatus::Phase::Driving ||
              status.phase == pipeline::CompletionStatus::Phase::Blocked);
  EXPECT_GT(status.planned_length, 1.0);
  {
    std::lock_guard lock(mutex);
    bool moved = false;
    for (const auto& c : commands) moved |= c.linear != 0.0 || c.angular != 0.0;
    EXPECT_TRUE(moved) << "it drives by itself; " << commands.size() << " commands, phase "
                       << pipeline::completionPhaseName(status.phase) << ", stop " << status.stop;
    for (const auto& c : commands) EXPECT_GE(c.linear, 0.0) << "and never backwards";
  }
  // The emergency stop ends it: the base stands, and the curator starts it again if she wants.
  engine.setEmergencyStop(true);
  drive.scans(3);
  status = engine.completionStatus();
  EXPECT_EQ(status.phase, pipeline::CompletionStatus::Phase::Stopped);
  EXPECT_EQ(status.message, "emergency stop");
  {
    std::lock_guard lock(mutex);
    ASSERT_FALSE(commands.empty());
    EXPECT_EQ(commands.back().linear, 0.0);
    EXPECT_EQ(commands.back().angular, 0.0);
  }
  engine.setEmergencyStop(false);
  drive.scans(3);
  EXPECT_EQ(engine.completionStatus().phase, pipeline::CompletionStatus::Phase::Stopped)
      << "released, it does not drive off by itself";
  engine.stop();
}

namespace {

/// The robot's true poses round the room's inside, legs joined by turns in place: 3 cm or
/// 0.05 rad per scan. Long enough (about 400 SLAM nodes) for nodes beyond the first submap.
std::vector<geometry::Pose2> roundTheRoom() {
  const std::vector<Eigen::Vector2d> corners{{1.5, 1.2}, {9.0, 1.2}, {9.0, 5.2}, {3.5, 5.2}, {3.5, 3.0}};
  std::vector<geometry::Pose2> poses{geometry::Pose2(corners[0].x(), corners[0].y(), 0.0)};
  for (size_t i = 1; i < corners.size(); ++i) {
    const Eigen::Vector2d d = corners[i] - corners[i - 1];
    const double heading = std::atan2(d.y(), d.x());
    for (;;) {
      const double turn = geometry::angleDiff(heading, poses.back().theta());
      if (std::abs(turn) < 1e-9) break;
      poses.push_back(geometry::Pose2(poses.back().x(), poses.back().y(),
                                      poses.back().theta() + std::clamp(turn, -0.05, 0.05)));
    }
    const int steps = int(std::ceil(d.norm() / 0.03));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector2d p = corners[i - 1] + d * (double(k) / steps);
      poses.push_back(geometry::Pose2(p.x(), p.y(), heading));
    }
  }
  return poses;
}

}  // namespace

TEST(EngineGuidance, TheSlamMapFollowsANodeTheCuratorMovedAndComesBackOnUndo) {
  pipeline::EngineOptions options;
  options.slam_enabled = true;
  options.look_around = false;
  pipeline::Engine engine(options);
  engine.start();
  const std::vector<geometry::Pose2> path = roundTheRoom();
  const std::vector<slam::synthetic::Wall> room = slam::synthetic::roomWalls();
  std::size_t step = 0;
  auto drive_to = [&](std::size_t end) {
    for (; step < std::min(end, path.size()); ++step) pushScan(engine, room, path[0], path[step], int(step));
    engine.flush();
  };
  drive_to(5);
  engine.requestNode(there("start"));
  drive_to(path.size() * 3 / 4);  // beyond the second corner: nodes past the first submap
  engine.requestNode(there("far"));
  drive_to(path.size());
  const auto computed = engine.computedTopology();
  ASSERT_TRUE(computed);
  const topology::Node *far = nullptr, *start = nullptr;
  for (const auto& n : computed->nodes()) {
    if (n.label == "far") far = &n;
    if (n.label == "start") start = &n;
  }
  ASSERT_TRUE(far && start);
  const auto slam_before = engine.latestSnapshot()->slam;
  ASSERT_TRUE(slam_before);
  const int key = far->anchor.key;
  ASSERT_GE(key, 130) << "the node must hang on a scan beyond the first submap";
  const geometry::Pose2 far_before = far->pose, start_before = start->pose;
  const int far_id = far->id;
  ASSERT_GE(slam_before->submaps.size(), 4u);
  const geometry::Pose2 last_submap_before = slam_before->submaps.back().T_map_grid;

  // She drags the node 0.3 m: the SLAM node it hangs on goes there, so the robot's own
  // (computed) map puts the node where she did, and the submaps around it move along.
  const geometry::Pose2 put(far_before.x() + 0.2, far_before.y() - 0.22, far_before.theta());
  engine.setTopologyEdits({topology::MoveNodeEdit{far_id, put}});
  engine.flush();
  auto computed_node = [&](int id) { return *engine.computedTopology()->find(id); };
  EXPECT_LT(computed_node(far_id).pose.distanceTo(put), 0.03)
      << computed_node(far_id).pose.x() << ", " << computed_node(far_id).pose.y();
  EXPECT_EQ(engine.topology()->find(far_id)->pose.translation(), put.translation());
  const auto slam_after = engine.latestSnapshot()->slam;
  const Eigen::Vector2d shift = put.translation() - far_before.translation();
  const Eigen::Vector2d key_moved =
      slam_after->trajectory[size_t(key)].translation() - slam_before->trajectory[size_t(key)].translation();
  EXPECT_LT((key_moved - shift).norm(), 0.03) << "key moved " << key_moved.transpose();
  const Eigen::Vector2d submap_moved =
      slam_after->submaps.back().T_map_grid.translation() - last_submap_before.translation();
  EXPECT_GT(submap_moved.dot(shift.normalized()), 0.6 * shift.norm()) << submap_moved.transpose();
  // The start of the map is its frame: it stays.
  EXPECT_LT(computed_node(start->id).pose.distanceTo(start_before), 0.03);

  // Undo: no correction, the map goes back to what the scans say.
  engine.setTopologyEdits({});
  engine.flush();
  EXPECT_LT(computed_node(far_id).pose.distanceTo(far_before), 0.03)
      << computed_node(far_id).pose.x() << ", " << computed_node(far_id).pose.y();
  engine.stop();
}

// The curator can ask for the finished map at any time (a replay that ended, a pause to review):
// the same single optimisation to convergence as QUIT, with no new one until new scans come.
TEST(EngineGuidance, OptimiseMapNowOptimisesOnceAndAgainOnlyAfterNewScans) {
  pipeline::Engine engine(lockStepSlam());
  engine.start();
  Drive drive{engine};
  drive.scans(135);
  const std::size_t before = optimisations(engine);
  engine.optimiseMapNow();
  engine.flush();
  EXPECT_EQ(optimisations(engine), before + 1);
  engine.optimiseMapNow();
  engine.flush();
  EXPECT_EQ(optimisations(engine), before + 1) << "no scan since: nothing to optimise";
  drive.scans(10);
  const std::size_t after_scans = optimisations(engine);
  engine.optimiseMapNow();
  engine.flush();
  EXPECT_EQ(optimisations(engine), after_scans + 1);
  // The guidance goes on: asking for the map is not QUIT.
  engine.requestNode(there("after"));
  drive.scans(3);
  EXPECT_TRUE(engine.takeGuidanceMessages().empty());
  engine.stop();
}
