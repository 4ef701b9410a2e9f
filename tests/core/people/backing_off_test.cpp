#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/people/follow_controller.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

/// A frame with the target (id 1), confirmed and seen, standing at `p` (robot at the origin).
PeopleFrame herAt(double t, Eigen::Vector2d p) {
  PeopleFrame f;
  f.timestamp = t;
  TrackedPerson person;
  person.id = 1;
  person.position = person.position_laser = p;
  person.seen = true;
  person.last_seen = t;
  f.people.push_back(person);
  return f;
}

/// Her two legs 0.1 m either side of her centre, across the line of sight.
sensors::LaserScan herLegs(double t, Eigen::Vector2d p) {
  return syntheticScan({{{p.x(), p.y() - 0.1}, 0.06}, {{p.x(), p.y() + 0.1}, 0.06}}, 20.0, t);
}

/// A ring of 16 transducers (8 ahead, 8 behind, every 22.5 deg) that hears nothing.
sensors::SonarRing quietRing(double t) {
  sensors::SonarRing r;
  r.timestamp = t;
  for (int i = 0; i < 16; ++i) {
    const double a = -std::numbers::pi + (i + 0.5) * std::numbers::pi / 8;
    r.T_base_sonar.emplace_back(0.25 * std::cos(a), 0.25 * std::sin(a), a);
  }
  r.ranges.assign(16, std::numeric_limits<float>::infinity());
  return r;
}

sensors::LaserScan openSpace(double t) { return syntheticScan({}, 20.0, t); }

sensors::VelocityCommand step(FollowController& f, const PeopleFrame& frame,
                              const sensors::LaserScan& scan, const sensors::SonarRing& ring) {
  return f.update(frame, scan, {}, &ring);
}

/// The transducer looking most nearly straight back.
size_t rearmost(const sensors::SonarRing& r) {
  size_t best = 0;
  for (size_t i = 0; i < r.T_base_sonar.size(); ++i)
    if (std::cos(r.T_base_sonar[i].theta()) < std::cos(r.T_base_sonar[best].theta())) best = i;
  return best;
}

}  // namespace

// She walked back to the robot and stands 0.7 m from its centre. With nothing watching behind
// it (no ring, or a ring of front sonars only), the robot does not move backwards.
TEST(BackingOff, WithoutRearSonarsTheRobotNeverReverses) {
  const Eigen::Vector2d her(0.7, 0.0);
  FollowController f;
  f.selectTarget(1);
  EXPECT_GE(f.update(herAt(0.0, her), herLegs(0.0, her), {}).linear, 0.0);
  EXPECT_FALSE(f.status().backing_off);
  sensors::SonarRing front = quietRing(0.1);
  for (size_t i = front.T_base_sonar.size(); i-- > 0;)
    if (front.T_base_sonar[i].x() < 0.0) {
      front.T_base_sonar.erase(front.T_base_sonar.begin() + long(i));
      front.ranges.erase(front.ranges.begin() + long(i));
    }
  ASSERT_EQ(front.ranges.size(), 8u);
  EXPECT_GE(f.update(herAt(0.1, her), herLegs(0.1, her), {}, &front).linear, 0.0);
  EXPECT_FALSE(f.status().backing_off);
}

// With rear sonars that hear nothing, it backs away slowly, facing her, until she is 1.2 m
// away (not just back in the 1 m band: no dithering on its edge), then stands.
TEST(BackingOff, BacksAwayFromHerOverAWayTheRearSonarsHearFree) {
  FollowController f;
  f.selectTarget(1);
  const Eigen::Vector2d her(0.8, 0.2);
  const auto cmd = step(f, herAt(0.0, her), herLegs(0.0, her), quietRing(0.0));
  EXPECT_LT(cmd.linear, -0.1);
  EXPECT_GE(cmd.linear, -f.options().back_off_speed - 1e-9);
  EXPECT_GT(cmd.angular, 0.0);  // she is a little to the left: it turns to face her
  EXPECT_LE(cmd.angular, f.options().wait_turn_rate + 1e-9);
  EXPECT_TRUE(f.status().backing_off);
  EXPECT_EQ(f.status().state, FollowState::Following);
  // 1.1 m: in the band, but not yet 1.2 m: on backing, more slowly.
  const Eigen::Vector2d nearer(1.1, 0.0);
  const auto on = step(f, herAt(0.1, nearer), herLegs(0.1, nearer), quietRing(0.1));
  EXPECT_LT(on.linear, 0.0);
  EXPECT_GT(on.linear, cmd.linear);
  // 1.25 m: far enough. It stands (she is nearer than the 1.5 m it keeps).
  const Eigen::Vector2d enough(1.25, 0.0);
  const auto stands = step(f, herAt(0.2, enough), herLegs(0.2, enough), quietRing(0.2));
  EXPECT_EQ(stands.linear, 0.0);
  EXPECT_FALSE(f.status().backing_off);
  // 1.1 m again, from outside: no backing until she comes within 1 m.
  EXPECT_EQ(step(f, herAt(0.3, nearer), herLegs(0.3, nearer), quietRing(0.3)).linear, 0.0);
}

// She steps so near that her legs are in the safety radius: it backs away rather than stand.
TEST(BackingOff, BacksAwayWhenSheIsInsideTheSafetyRadius) {
  FollowController f;
  f.selectTarget(1);
  const Eigen::Vector2d her(0.45, 0.0);
  const auto cmd = step(f, herAt(0.0, her), herLegs(0.0, her), quietRing(0.0));
  EXPECT_LT(cmd.linear, 0.0);
  EXPECT_TRUE(f.status().backing_off);
}

// An echo 0.3 m behind (a visitor, a plinth), an old ring, or a NaN reading: it stands.
TEST(BackingOff, StandsWhenTheWayBehindIsNotKnownToBeFree) {
  const Eigen::Vector2d her(0.7, 0.0);
  auto run = [&](const sensors::SonarRing& ring) {
    FollowController f;
    f.selectTarget(1);
    const auto cmd = f.update(herAt(1.0, her), herLegs(1.0, her), {}, &ring);
    EXPECT_EQ(f.status().backing_off, cmd.linear < 0.0);
    return cmd.linear;
  };
  sensors::SonarRing echo = quietRing(1.0);
  echo.ranges[rearmost(echo)] = 0.3f;
  EXPECT_EQ(run(echo), 0.0);
  sensors::SonarRing nan = quietRing(1.0);
  nan.ranges[rearmost(nan)] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(run(nan), 0.0);
  EXPECT_EQ(run(quietRing(0.5)), 0.0);  // heard 0.5 s before the scan
  EXPECT_LT(run(quietRing(1.0)), 0.0);  // the same, fresh and quiet: it backs off
  // A transducer looking back and to the right (124 deg off ahead) hears something 0.4 m out,
  // beside the way straight behind: the robot would swing into it. It stands.
  sensors::SonarRing oblique = quietRing(1.0);
  size_t k = 0;
  for (size_t i = 0; i < oblique.T_base_sonar.size(); ++i)
    if (std::abs(oblique.T_base_sonar[i].theta() + 2.16) < 0.01) k = i;
  ASSERT_NEAR(oblique.T_base_sonar[k].theta(), -2.16, 0.01);
  oblique.ranges[k] = 0.4f;
  EXPECT_EQ(run(oblique), 0.0);
  // An echo far enough behind does not stop it.
  sensors::SonarRing far = quietRing(1.0);
  far.ranges[rearmost(far)] = 1.5f;
  EXPECT_LT(run(far), 0.0);
}

// Someone else's body comes too near the front: that is an obstacle stop, not a reason to back
// away (and into whatever the crowd has behind the robot).
TEST(BackingOff, NotFromSomeoneElse) {
  FollowController f;
  f.selectTarget(1);
  // She is near enough to back away from (0.9 m), but the visitor is nearer still.
  const Eigen::Vector2d her(0.85, 0.3), visitor(0.45, -0.15);
  PeopleFrame frame = herAt(0.0, her);
  TrackedPerson v = frame.people.front();
  v.id = 2;
  v.position = v.position_laser = visitor;
  frame.people.push_back(v);
  const auto scan = syntheticScan({{{her.x(), her.y() - 0.1}, 0.06}, {{her.x(), her.y() + 0.1}, 0.06},
                                   {{visitor.x(), visitor.y() - 0.1}, 0.06},
                                   {{visitor.x(), visitor.y() + 0.1}, 0.06}},
                                  20.0, 0.0);
  const auto cmd = step(f, frame, scan, quietRing(0.0));
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
  EXPECT_FALSE(f.status().backing_off);
}

// Lost while backing off: the loss stops it at once, as any loss does.
TEST(BackingOff, ALossStopsTheBacking) {
  FollowController f;
  f.selectTarget(1);
  const Eigen::Vector2d her(0.7, 0.0);
  ASSERT_LT(step(f, herAt(0.0, her), herLegs(0.0, her), quietRing(0.0)).linear, 0.0);
  PeopleFrame gone = herAt(0.3, her);
  gone.people.front().seen = false;
  gone.people.front().last_seen = 0.0;
  const auto cmd = step(f, gone, openSpace(0.3), quietRing(0.3));
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  EXPECT_FALSE(f.status().backing_off);
}

// A post the laser saw before the robot turned round to face her lies behind it now,
// remembered. It blocks the way back until a rear sonar hears an echo from beyond it (a
// visitor who stood there has walked on): silence proves nothing, a sonar can miss a surface.
TEST(BackingOff, ARememberedReturnBehindBlocksTheWayUntilASonarHearsPastIt) {
  const geometry::Pose2 turned(0.0, 0.0, std::numbers::pi), facing(0.0, 0.0, 0.0);
  const Eigen::Vector2d her(0.7, 0.0);
  auto run = [&](const Eigen::Vector2d& post, float rear_echo) {  // odom = base once facing her
    FollowController f;
    f.selectTarget(1);
    // Turned round: the post ahead in view, she (to be) behind.
    f.update(herAt(0.0, turned.inverse() * her),
             syntheticScan({{turned.inverse() * post, 0.02}}, 20.0, 0.0), turned);
    sensors::SonarRing ring = quietRing(0.1);
    ring.ranges[rearmost(ring)] = rear_echo;
    return f.update(herAt(0.1, her), herLegs(0.1, her), facing, &ring).linear;
  };
  const sensors::SonarRing ring = quietRing(0.0);
  const Eigen::Vector2d on_axis = ring.T_base_sonar[rearmost(ring)] * Eigen::Vector2d(0.3, 0.0);
  const float inf = std::numeric_limits<float>::infinity();
  // On the axis of the rearmost sonar, 0.3 m out. It hears a wall 1.5 m out: the post is gone.
  EXPECT_LT(run(on_axis, 1.5f), 0.0);
  // It hears nothing at all: the post stays, and blocks the way.
  EXPECT_EQ(run(on_axis, inf), 0.0);
  // Straight back, 0.5 m from the centre: between the cones of the two rearmost sonars
  // (+-168.75 deg here), so no echo tells it gone.
  EXPECT_EQ(run({-0.5, 0.0}, 1.5f), 0.0);
}

// Stopped mid-back-off and engaged again on someone else 1.1 m away, who never came within
// 1 m: nothing to back away from.
TEST(BackingOff, ANewTargetStartsWithoutTheOldBackOff) {
  FollowController f;
  f.selectTarget(1);
  const Eigen::Vector2d her(0.8, 0.0);
  ASSERT_LT(step(f, herAt(0.0, her), herLegs(0.0, her), quietRing(0.0)).linear, 0.0);
  f.disengage();
  f.selectTarget(1);
  const Eigen::Vector2d farther(1.1, 0.0);
  EXPECT_EQ(step(f, herAt(0.1, farther), herLegs(0.1, farther), quietRing(0.1)).linear, 0.0);
  EXPECT_FALSE(f.status().backing_off);
}

// Set to keep 1.0 m, it backs away only from nearer than 0.8 m and only to 0.95 m: never to
// where it would drive forwards again.
TEST(BackingOff, StaysShortOfTheDistanceItKeeps) {
  FollowOptions o;
  o.distance = 1.0;
  auto first = [&](Eigen::Vector2d her) {
    FollowController f(o);
    f.selectTarget(1);
    return step(f, herAt(0.0, her), herLegs(0.0, her), quietRing(0.0)).linear;
  };
  EXPECT_EQ(first({0.9, 0.0}), 0.0);
  EXPECT_LT(first({0.7, 0.0}), 0.0);
  FollowController f(o);
  f.selectTarget(1);
  ASSERT_LT(step(f, herAt(0.0, {0.7, 0.0}), herLegs(0.0, {0.7, 0.0}), quietRing(0.0)).linear, 0.0);
  EXPECT_EQ(step(f, herAt(0.1, {0.96, 0.0}), herLegs(0.1, {0.96, 0.0}), quietRing(0.1)).linear, 0.0);
}

// Something the laser misses (a glass case, a plinth below its plane) heard by a front sonar
// 0.1 m out, inside the safety radius: the robot stops.
TEST(BackingOff, AFrontEchoTheLaserDoesNotExplainStopsTheRobot) {
  const Eigen::Vector2d her(2.5, 0.0);
  sensors::SonarRing ring = quietRing(0.0);
  size_t ahead = 0;
  for (size_t i = 0; i < ring.T_base_sonar.size(); ++i)
    if (std::cos(ring.T_base_sonar[i].theta()) > std::cos(ring.T_base_sonar[ahead].theta())) ahead = i;
  ring.ranges[ahead] = 0.1f;
  FollowController f;
  f.selectTarget(1);
  const auto cmd = step(f, herAt(0.0, her), herLegs(0.0, her), ring);
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
  FollowController g;
  g.selectTarget(1);
  EXPECT_GT(g.update(herAt(0.0, her), herLegs(0.0, her), {}).linear, 0.0);  // no sonar: it drives
}
