#include <gtest/gtest.h>

#include <mutex>
#include <vector>

#include "../people/people_test_util.h"
#include "core/pipeline/engine.h"

using namespace cicerone;
using namespace cicerone::people::testing;

namespace {

struct Recorder {
  std::mutex m;
  std::vector<sensors::VelocityCommand> cmds;
  void listenTo(pipeline::Engine& engine) {
    engine.setCommandListener([this](const sensors::VelocityCommand& c) {
      std::lock_guard l(m);
      cmds.push_back(c);
    });
  }
  sensors::VelocityCommand last() {
    std::lock_guard l(m);
    return cmds.empty() ? sensors::VelocityCommand{} : cmds.back();
  }
};

/// A person walking away along x at 0.5 m/s from x0, with a simple gait: legs 0.2 m apart
/// across, the swing leg sliding ahead.
std::vector<Disc> walker(double t, double x0) {
  const double x = x0 + 0.5 * t;
  const double phase = std::fmod(t, 0.8) / 0.8;
  const double swing = 0.3 * (phase - 0.5);
  return {{{x + swing, 0.1}, 0.06}, {{x - swing, -0.1}, 0.06}};
}

/// One 0.1 s step of a standing robot: odometry, then a scan with the walker in it (or empty).
void stepWith(pipeline::Engine& engine, double& t, bool person) {
  t += 0.1;
  engine.push(sensors::Odometry{t, geometry::Pose2(), 0.0, 0.0});
  engine.push(syntheticScan(person ? walker(t, 0.8) : std::vector<Disc>{}, 8.0, t));
  engine.flush();
}

/// Starts the engine with FOLLOW on and the walker in front for 3 s; returns the time.
double startFollowingAWalker(pipeline::Engine& engine) {
  engine.start();
  engine.setFollow(true);
  double t = 0.0;
  while (t < 3.0) stepWith(engine, t, true);
  return t;
}

}  // namespace

TEST(EngineFollow, FollowsAWalkerThenStopsWithinAFewTenthsWhenSheIsLost) {
  pipeline::Engine engine;
  Recorder rec;
  rec.listenTo(engine);
  double t = startFollowingAWalker(engine);
  auto step = [&](bool person) { stepWith(engine, t, person); };
  EXPECT_EQ(engine.followStatus().state, people::FollowState::Following);
  EXPECT_GT(rec.last().linear, 0.2);
  ASSERT_GT(engine.followStatus().target_id, 0);
  const double last_seen = t;
  while (t < last_seen + 0.5) step(false);
  EXPECT_EQ(engine.followStatus().state, people::FollowState::Waiting);
  EXPECT_EQ(rec.last().linear, 0.0);
  // The commanded speed was zero within 0.3 s of the last scan that saw her.
  double stopped_at = -1.0;
  {
    std::lock_guard l(rec.m);
    for (const auto& c : rec.cmds)
      if (c.timestamp > last_seen && c.linear == 0.0 && stopped_at < 0) stopped_at = c.timestamp;
  }
  ASSERT_GT(stopped_at, 0.0);
  EXPECT_LE(stopped_at - last_seen, 0.3 + 1e-9);
  EXPECT_LE(engine.followStatus().max_stop_time, 0.3 + 1e-9);
  // E-stop has priority and latches; FOLLOW stays engaged behind it.
  engine.setEmergencyStop(true);
  step(true);
  EXPECT_EQ(rec.last().linear, 0.0);
  EXPECT_EQ(engine.latestSnapshot()->follow.state, people::FollowState::EmergencyStop);
  engine.setEmergencyStop(false);
  engine.setFollow(false);
  step(true);
  EXPECT_EQ(engine.followStatus().state, people::FollowState::Off);
  ASSERT_TRUE(engine.latestSnapshot()->people);
  engine.stop();
}

TEST(EngineFollow, WatchdogStopsTheBaseWhenTheSourceGoesQuiet) {
  pipeline::Engine engine;
  Recorder rec;
  rec.listenTo(engine);
  startFollowingAWalker(engine);
  ASSERT_GT(rec.last().linear, 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // the link is dead
  EXPECT_EQ(rec.last().linear, 0.0);
  engine.stop();
}

TEST(EngineFollow, QuitEndsTheGuidanceAndTheFollowing) {
  // QUIT ends the curator's guidance: the robot stops following her and stands, instead of
  // waiting for her (or driving after her) once the session is over.
  pipeline::Engine engine;
  Recorder rec;
  rec.listenTo(engine);
  double t = startFollowingAWalker(engine);
  ASSERT_EQ(engine.followStatus().state, people::FollowState::Following);
  ASSERT_GT(rec.last().linear, 0.2);
  engine.quitGuidance();
  for (int k = 0; k < 3; ++k) stepWith(engine, t, true);  // she walks on in front of it
  EXPECT_EQ(engine.followStatus().state, people::FollowState::Off);
  EXPECT_EQ(rec.last().linear, 0.0);
  engine.stop();
}
