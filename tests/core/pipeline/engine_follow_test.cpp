#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {

/// A ring of 16 sonars every 22.5 deg, 8 of them looking backwards, that hears nothing.
sensors::SonarRing quietRing(double t) {
  sensors::SonarRing r;
  r.timestamp = t;
  for (int i = 0; i < 16; ++i) {
    const double a = -M_PI + (i + 0.5) * M_PI / 8;
    r.T_base_sonar.emplace_back(0.25 * std::cos(a), 0.25 * std::sin(a), a);
  }
  r.ranges.assign(16, std::numeric_limits<float>::infinity());
  return r;
}

/// Followed walking away, she turns back and comes to stand 0.6 m in front of the robot
/// (which stands: the test plays its odometry). Returns the time; `ring` each step or not.
double sheComesBackToTheRobot(pipeline::Engine& engine, Recorder& rec, bool ring, double& min_linear) {
  double t = startFollowingAWalker(engine);  // she is 2.3 m out now
  const double turned = t;
  min_linear = 0.0;
  while (t < turned + 4.0) {
    t += 0.1;
    const double x = std::max(0.6, 2.3 - 0.5 * (t - turned));
    engine.push(sensors::Odometry{t, geometry::Pose2(), 0.0, 0.0});
    if (ring) engine.push(quietRing(t));
    engine.push(syntheticScan({{{x, 0.1}, 0.06}, {{x, -0.1}, 0.06}}, 8.0, t));
    engine.flush();
    min_linear = std::min(min_linear, rec.last().linear);
  }
  return t;
}

}  // namespace

// With rear sonars that hear the way free, FOLLOW backs away from her; the engine lets it.
// Without them it stands. When the laser and the sonars go quiet while odometry goes on, the
// backing stops once the last ring is too old to watch anything (0.15 s) and the governor has
// braked (0.08 s from 0.25 m/s): within the 0.3 s a stop may take.
TEST(EngineFollow, BacksAwayOnlyWhileTheRearSonarsAreFreshAndStopsWhenTheSensorsGoQuiet) {
  {
    pipeline::Engine engine;
    Recorder rec;
    rec.listenTo(engine);
    double min_linear = 0.0;
    sheComesBackToTheRobot(engine, rec, false, min_linear);
    EXPECT_GE(min_linear, 0.0) << "it reversed without anything watching behind it";
  }
  pipeline::Engine engine;
  Recorder rec;
  rec.listenTo(engine);
  double min_linear = 0.0;
  double t = sheComesBackToTheRobot(engine, rec, true, min_linear);
  EXPECT_LT(min_linear, -0.05) << "it never backed away";
  EXPECT_GE(min_linear, -0.25 - 1e-9);
  ASSERT_LT(rec.last().linear, 0.0);
  // Laser and sonars stop; odometry goes on.
  const double quiet_from = t;
  while (t < quiet_from + 1.0) {
    t += 0.02;
    engine.push(sensors::Odometry{t, geometry::Pose2(), 0.0, 0.0});
    engine.flush();
  }
  EXPECT_GE(rec.last().linear, 0.0);
  double reversing_until = quiet_from;
  {
    std::lock_guard l(rec.m);
    for (const auto& c : rec.cmds)
      if (c.timestamp > quiet_from && c.linear < 0.0) reversing_until = c.timestamp;
  }
  EXPECT_LE(reversing_until - quiet_from, 0.3 + 1e-9);
  engine.stop();
}
