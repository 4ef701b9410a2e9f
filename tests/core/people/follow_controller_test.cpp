#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/people/follow_controller.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

/// A frame with one confirmed, moving person at `p` (odom = base = laser frame: robot at 0).
PeopleFrame frameWith(double t, Eigen::Vector2d p, int id = 1, bool seen = true,
                      double last_seen = -1.0) {
  PeopleFrame f;
  f.timestamp = t;
  TrackedPerson person;
  person.id = id;
  person.position = person.position_laser = p;
  person.velocity = {0.5, 0.0};
  person.seen = seen;
  person.last_seen = last_seen < 0 ? t : last_seen;
  f.people.push_back(person);
  return f;
}

sensors::LaserScan openSpace(double t) { return syntheticScan({}, 20.0, t); }

}  // namespace

TEST(FollowController, PicksTheClosestMovingPersonWithinOneMetreInFront) {
  FollowController f;
  f.engage();
  auto far = frameWith(0.0, {2.5, 0.0}, 1);
  f.update(far, openSpace(0.0), {});
  EXPECT_EQ(f.status().state, FollowState::Searching);  // 2.2 m from the front: too far
  auto both = frameWith(0.1, {2.5, 0.0}, 1);
  TrackedPerson near = both.people[0];
  near.id = 2;
  near.position = near.position_laser = {1.1, 0.1};
  both.people.push_back(near);
  const auto cmd = f.update(both, openSpace(0.1), {});
  EXPECT_EQ(f.status().target_id, 2);
  EXPECT_EQ(f.status().state, FollowState::Following);
  EXPECT_GE(cmd.linear, 0.0);
}

TEST(FollowController, KeepsTheDistanceAndNeverReverses) {
  FollowController f;
  f.selectTarget(1);
  const auto ahead = f.update(frameWith(0.0, {2.5, 0.0}), openSpace(0.0), {});
  EXPECT_GT(ahead.linear, 0.3);  // 1 m too far: drive
  const auto close = f.update(frameWith(0.1, {0.9, 0.0}), openSpace(0.1), {});
  EXPECT_EQ(close.linear, 0.0);  // too close: stop, never back up
  FollowController g;
  g.selectTarget(1);
  const auto left = g.update(frameWith(0.2, {1.5, 1.0}), openSpace(0.2), {});
  EXPECT_GT(left.angular, 0.0);  // she is to the left: turn left
  EXPECT_LE(left.angular, f.options().max_angular + 1e-9);
}

TEST(FollowController, StopsAndWaitsForTheSameIdentityWhenLost) {
  FollowController f;
  f.selectTarget(1);
  EXPECT_GT(f.update(frameWith(0.0, {2.5, 0.0}), openSpace(0.0), {}).linear, 0.0);
  // She is not seen at 0.2 s (last seen at 0.0): stop at once.
  const auto lost = f.update(frameWith(0.2, {2.6, 0.0}, 1, false, 0.0), openSpace(0.2), {});
  EXPECT_EQ(lost.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  EXPECT_EQ(f.status().losses, 1);
  // Someone else walks right in front: not followed.
  f.update(frameWith(0.3, {1.2, 0.0}, 7), openSpace(0.3), {});
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  EXPECT_EQ(f.status().target_id, 1);
  // She is back: following again.
  EXPECT_GT(f.update(frameWith(0.4, {2.6, 0.0}), openSpace(0.4), {}).linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::Following);
}

TEST(FollowController, StopsForAnObstacleInTheSafetyRadius) {
  FollowController f;
  f.selectTarget(1);
  // A thin post 0.3 m in front of the laser (0.3 m from the base centre here).
  const auto cmd =
      f.update(frameWith(0.0, {2.5, 0.0}), syntheticScan({{{0.3, 0.1}, 0.02}}, 20.0), {});
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_LT(cmd.angular, 0.0);  // on the spot, away from the post on its left
  EXPECT_LE(std::abs(cmd.angular), f.options().wait_turn_rate + 1e-9);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
}

// She turned back and walks past the robot on its right, so close that her legs are in the
// safety radius: it stays put, but turns towards her (not away, as from a post), so that she
// does not leave the laser's view beside it.
TEST(FollowController, TurnsTowardsHerWhenSheIsWhatCameTooNear) {
  FollowController f;
  f.selectTarget(1);
  const Eigen::Vector2d her(0.3, -0.25);
  const auto cmd = f.update(frameWith(0.0, her),
                            syntheticScan({{{her.x(), her.y() - 0.1}, 0.06}, {{her.x(), her.y() + 0.1}, 0.06}}, 20.0), {});
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
  EXPECT_LT(cmd.angular, -f.options().wait_turn_rate);  // to the right, faster than away from a post
  EXPECT_GE(cmd.angular, -f.options().max_angular - 1e-9);
}

// A visitor stands beside the robot's front, her legs just outside the safety radius (0.44 m
// from the base centre at the nearest) but her body 0.05 m from the base: it must not crawl on
// into her.
TEST(FollowController, StopsForAPersonsBodyNotOnlyHerLegs) {
  FollowController f;
  f.selectTarget(1);
  PeopleFrame frame = frameWith(0.0, {2.5, 0.0});
  TrackedPerson visitor = frame.people[0];
  visitor.id = 2;
  visitor.velocity = {0.0, 0.0};
  visitor.position = visitor.position_laser = {0.34, 0.43};  // 0.55 m from the base centre
  frame.people.push_back(visitor);
  const auto legs = syntheticScan({{{0.27, 0.43}, 0.06}, {{0.42, 0.41}, 0.06}}, 20.0);
  for (float r : legs.ranges) ASSERT_GT(r, 0.42f - 0.01f);  // nothing in the safety radius
  const auto cmd = f.update(frame, legs, {});
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
  // Beside or behind the axle she is not in its way: a forward move takes it away from her.
  FollowController g;
  g.selectTarget(1);
  frame.people[1].position = frame.people[1].position_laser = {-0.05, 0.5};
  const auto on = g.update(frame, openSpace(0.0), {});
  EXPECT_GT(on.linear, 0.0);
  EXPECT_EQ(g.status().state, FollowState::Following);
}

// Someone the tracker has not confirmed (she stood still, or walks back to the robot and has
// just come into view) has a body as wide as anybody's: her legs, 0.56 and 0.65 m from the base
// centre, outside the safety radius and beside its way, stop it as a confirmed person's body
// does. A chair leg there (on the clutter map) does not. The guided tour's seed 6, session 16: the robot crept on into
// the curator walking back to it, not yet confirmed, her legs just outside the safety radius.
TEST(FollowController, StopsForTheLegsOfSomeoneNotYetConfirmed) {
  const auto legs = syntheticScan({{{0.30, 0.47}, 0.06}, {{0.46, 0.46}, 0.06}}, 20.0);
  for (float r : legs.ranges) ASSERT_GT(r, 0.42f - 0.01f);  // nothing in the safety radius
  PeopleFrame frame = frameWith(0.0, {2.5, 0.0});  // only the target is a confirmed person
  LegCandidate left, right;
  left.position = {0.30, 0.47};
  right.position = {0.46, 0.46};
  frame.candidates = {left, right};
  FollowController f;
  f.selectTarget(1);
  const auto cmd = f.update(frame, legs, {});
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
  // Waiting for the target, it does not creep towards her either.
  FollowController waiting;
  waiting.selectTarget(1);
  waiting.update(frameWith(0.0, {1.5, 0.0}), openSpace(0.0), {});
  PeopleFrame lost = frameWith(5.0, {1.5, 0.0}, 1, false, 0.0);
  lost.candidates = frame.candidates;
  // The fastest it drives (either way) over 3 s of waiting for her, lost since 0 s.
  auto fastestWhileWaiting = [&](FollowController& c) {
    double fastest = 0.0;
    for (double t = 5.0; t < 8.0; t += 0.1) {
      lost.timestamp = t;
      auto scan = legs;
      scan.timestamp = t;
      fastest = std::max(fastest, std::abs(c.update(lost, scan, {}).linear));
    }
    return fastest;
  };
  EXPECT_EQ(fastestWhileWaiting(waiting), 0.0);
  // The same returns known as a chair's legs: it follows on.
  for (LegCandidate& c : frame.candidates) c.clutter = true;
  FollowController g;
  g.selectTarget(1);
  const auto on = g.update(frame, legs, {});
  EXPECT_GT(on.linear, 0.0);
  EXPECT_EQ(g.status().state, FollowState::Following);
  // Without the rule it would have driven on, and crept while waiting (what the test guards).
  FollowOptions without;
  without.stop_for_unconfirmed_legs = false;
  for (LegCandidate& c : frame.candidates) c.clutter = false;
  FollowController h(without);
  h.selectTarget(1);
  EXPECT_GT(h.update(frame, legs, {}).linear, 0.0);
  FollowController creeping(without);
  creeping.selectTarget(1);
  creeping.update(frameWith(0.0, {1.5, 0.0}), openSpace(0.0), {});
  EXPECT_GT(fastestWhileWaiting(creeping), 0.0);
}

TEST(FollowController, SlowsForWhatIsAhead) {
  FollowController f;
  f.selectTarget(1);
  // A wall 0.8 m ahead beyond her: she is 2.5 m away, but the way is free for 0.5 m only.
  const auto cmd = f.update(frameWith(0.0, {2.5, 0.6}), syntheticScan({}, 0.8), {});
  EXPECT_LT(cmd.linear, 0.25);
}

TEST(FollowController, EmergencyStopHasPriority) {
  FollowController f;
  f.selectTarget(1);
  f.setEmergencyStop(true);
  const auto cmd = f.update(frameWith(0.0, {2.5, 0.0}), openSpace(0.0), {});
  EXPECT_EQ(cmd.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::EmergencyStop);
  f.setEmergencyStop(false);
  EXPECT_GT(f.update(frameWith(0.1, {2.5, 0.0}), openSpace(0.1), {}).linear, 0.0);
}

TEST(FollowController, DistanceIsClampedToItsRange) {
  FollowOptions o;
  o.distance = 5.0;
  EXPECT_DOUBLE_EQ(FollowController(o).options().distance, 2.5);
  o.distance = 0.2;
  EXPECT_DOUBLE_EQ(FollowController(o).options().distance, 1.0);
}

TEST(FollowController, WhileWaitingTurnsInPlaceTowardsWhereSheWasLastSeen) {
  FollowController f;
  f.selectTarget(1);
  // She walks off to the left at 2 m and is lost (round a door frame, out of the 180° view).
  f.update(frameWith(0.0, {1.2, 1.6}), openSpace(0.0), {});
  PeopleFrame gone;
  gone.timestamp = 0.1;
  const auto first = f.update(gone, openSpace(0.1), {});
  EXPECT_EQ(first.linear, 0.0);  // the stop comes first...
  EXPECT_EQ(first.angular, 0.0);
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  gone.timestamp = 0.8;  // ...then, stopped, a slow turn on the spot towards her
  const auto later = f.update(gone, openSpace(0.8), {});
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  EXPECT_EQ(later.linear, 0.0);
  EXPECT_GT(later.angular, 0.0);
  EXPECT_LE(later.angular, f.options().wait_turn_rate + 1e-9);
  EXPECT_TRUE(f.status().turning_to_last_seen);
}

TEST(FollowController, WhileWaitingCreepsAlongHerTrailButNeverBackwards) {
  FollowController f;
  f.selectTarget(1);
  // She walked straight ahead to 3 m and vanished there (through a door).
  for (int k = 0; k <= 10; ++k)
    f.update(frameWith(0.1 * k, {1.5 + 0.15 * k, 0.0}), openSpace(0.1 * k), {});
  PeopleFrame gone;
  gone.timestamp = 1.2;
  EXPECT_EQ(f.update(gone, openSpace(1.2), {}).linear, 0.0);  // stop at once
  gone.timestamp = 2.0;
  const auto creep = f.update(gone, openSpace(2.0), {});
  EXPECT_GT(creep.linear, 0.0);
  EXPECT_LE(creep.linear, f.options().creep_speed + 1e-9);
  EXPECT_TRUE(f.status().creeping_along_trail);
  EXPECT_EQ(f.status().state, FollowState::Waiting);
  // Her trail behind the robot is never driven: the robot turns on the spot instead.
  FollowController g;
  g.selectTarget(1);
  g.update(frameWith(0.0, {-2.0, 0.3}), openSpace(0.0), {});
  gone.timestamp = 0.1;
  g.update(gone, openSpace(0.1), {});
  gone.timestamp = 1.0;
  const auto behind = g.update(gone, openSpace(1.0), {});
  EXPECT_EQ(behind.linear, 0.0);
  EXPECT_NE(behind.angular, 0.0);
}

TEST(FollowController, CrawlsPastAJambBesideItButStopsForOneAhead) {
  FollowController f;
  f.selectTarget(1);
  // A jamb 0.38 m to the left of the base centre, level with the axle (laser at x = 0 here).
  const auto beside =
      f.update(frameWith(0.0, {2.5, 0.0}), syntheticScan({{{0.0, 0.4}, 0.02}}, 20.0), {});
  EXPECT_EQ(f.status().state, FollowState::Following);
  EXPECT_GT(beside.linear, 0.0);
  EXPECT_LE(beside.linear, f.options().crawl_speed + 1e-9);
  const auto ahead =
      f.update(frameWith(0.1, {2.5, 0.0}), syntheticScan({{{0.3, 0.2}, 0.02}}, 20.0, 0.1), {});
  EXPECT_EQ(ahead.linear, 0.0);
  EXPECT_EQ(f.status().state, FollowState::ObstacleStop);
}

// The museum, seed 1 (session 12): the laser sits 0.15 m ahead of the axle, so a door jamb
// the robot turned past lay beside its front, where a forward move sweeps but no beam looks;
// it crept into it and stood there touching it. What it saw near it is remembered while out
// of the laser's view.
TEST(FollowController, RemembersAJambThatTurnedOutOfTheLasersView) {
  const geometry::Pose2 T_base_laser(0.15, 0.0, 0.0);
  const Eigen::Vector2d jamb(0.12, 0.26);  // odom; 0.286 m from the base centre at the origin
  auto scanFrom = [&](const geometry::Pose2& base, bool jamb_there, double t) {
    const geometry::Pose2 T_laser_odom = (base * T_base_laser).inverse();
    std::vector<Disc> discs;
    if (jamb_there) discs.push_back({T_laser_odom * jamb, 0.01});
    sensors::LaserScan s = syntheticScan(discs, 20.0, t);
    s.T_base_laser = T_base_laser;
    return s;
  };
  const geometry::Pose2 turned(0.0, 0.0, 0.7), straight(0.0, 0.0, 0.0);
  const Eigen::Vector2d her(2.5, 0.0);
  // Turned left, the jamb is in view (68° left of the laser); then the robot faced her.
  {
    FollowController f;
    f.selectTarget(1);
    f.update(frameWith(0.0, turned.inverse() * her), scanFrom(turned, true, 0.0), turned);
    // Now it lies behind the laser's ±90° line, 0.12 m ahead of the axle, 0.26 m to the left:
    // a forward move would hit it. The robot stays, turning away from it.
    const auto cmd = f.update(frameWith(0.1, her), scanFrom(straight, true, 0.1), straight);
    EXPECT_EQ(cmd.linear, 0.0);
    EXPECT_LT(cmd.angular, 0.0);
  }
  // Without having seen it, the robot would have driven on (the hazard this guards against).
  {
    FollowController f;
    f.selectTarget(1);
    EXPECT_GT(f.update(frameWith(0.1, her), scanFrom(straight, true, 0.1), straight).linear, 0.0);
  }
  // What the laser looks at again and finds gone is forgotten (a visitor who stood there).
  {
    FollowController f;
    f.selectTarget(1);
    f.update(frameWith(0.0, turned.inverse() * her), scanFrom(turned, true, 0.0), turned);
    f.update(frameWith(0.1, turned.inverse() * her), scanFrom(turned, false, 0.1), turned);
    EXPECT_GT(f.update(frameWith(0.2, her), scanFrom(straight, false, 0.2), straight).linear, 0.0);
  }
}

namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

double distanceToSegment(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d d = s.b - s.a;
  const double u = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (s.a + u * d - p).norm();
}

/// A 361-beam, 180° scan from `pose` (laser at the base centre) of walls and two legs.
sensors::LaserScan castScan(const geometry::Pose2& pose, const std::vector<Segment>& walls,
                            const Eigen::Vector2d& her, double t) {
  sensors::LaserScan s = syntheticScan({}, 1e9, t);  // the beam layout; ranges below
  const std::vector<Disc> legs = {{her + Eigen::Vector2d(0.0, 0.1), 0.06},
                                  {her - Eigen::Vector2d(0.0, 0.1), 0.06}};
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double a = pose.theta() + s.angle_min + double(i) * s.angle_increment;
    const Eigen::Vector2d o = pose.translation(), d(std::cos(a), std::sin(a));
    double r = 30.0;
    for (const Segment& w : walls) {
      // o + r d = w.a + u (w.b - w.a)
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d q = w.a - o;
      const double rr = (q.x() * e.y() - q.y() * e.x()) / den;
      const double u = (q.x() * d.y() - q.y() * d.x()) / den;
      if (rr > 0.0 && u >= 0.0 && u <= 1.0) r = std::min(r, rr);
    }
    for (const Disc& c : legs) {
      const double b = d.dot(c.center - o);
      const double disc = b * b - (c.center - o).squaredNorm() + c.radius * c.radius;
      if (disc >= 0 && b - std::sqrt(disc) > 0) r = std::min(r, b - std::sqrt(disc));
    }
    s.ranges[i] = float(r);
  }
  return s;
}

/// A closed loop on a flat plan: she walks `path` at 0.8 m/s, waiting while the robot is more
/// than 2.3 m behind (the simulator's curator); the base follows each command for 0.1 s.
struct DoorRun {
  geometry::Pose2 robot;
  Eigen::Vector2d her;
  double min_clearance = 1e9;  ///< m between the footprint and the walls, over the run
  bool through = false;        ///< `arrived` held before the time ran out
};

DoorRun followThroughDoor(const std::vector<Segment>& walls, const std::vector<Eigen::Vector2d>& path,
                          geometry::Pose2 robot,
                          const std::function<bool(const DoorRun&)>& arrived,
                          const std::function<bool(const DoorRun&, size_t leg)>& glitch = {}) {
  FollowController f;
  f.selectTarget(1);
  DoorRun run{robot, path[0]};
  size_t leg = 1;
  for (int k = 0; k < 600 && !run.through; ++k) {
    const double t = 0.1 * k;
    const bool lagging = (run.robot.translation() - run.her).norm() > 2.3;
    if (!lagging && leg < path.size()) {
      const Eigen::Vector2d to = path[leg] - run.her;
      if (to.norm() <= 0.08)
        run.her = path[leg++];
      else
        run.her += 0.08 * to.normalized();
    }
    const bool blind = glitch && glitch(run, leg == path.size());
    const auto scan = castScan(run.robot, blind ? std::vector<Segment>{} : walls, run.her, t);
    const auto cmd = f.update(frameWith(t, run.her), scan, run.robot);
    EXPECT_GE(cmd.linear, 0.0);  // never backwards
    EXPECT_LE(cmd.linear, f.options().max_linear + 1e-9);
    EXPECT_LE(std::abs(cmd.angular), f.options().max_angular + 1e-9);
    const double th = run.robot.theta() + 0.5 * 0.1 * cmd.angular;
    run.robot = geometry::Pose2(run.robot.x() + 0.1 * cmd.linear * std::cos(th),
                                run.robot.y() + 0.1 * cmd.linear * std::sin(th),
                                run.robot.theta() + 0.1 * cmd.angular);
    for (const Segment& w : walls)
      run.min_clearance =
          std::min(run.min_clearance,
                   distanceToSegment(run.robot.translation(), w) - f.options().robot_radius);
    run.through = arrived(run);
  }
  return run;
}

}  // namespace

// The museum's deadlock (main tour, seeds 2–5): she walked through a door and turned behind
// its jamb, and waits for the robot 2.3 m away; the straight line to her crosses the jamb.
// One scan from the doorway saw past the jamb (a wall seen edge-on), which used to make the
// robot forget her way round it; then it faced her with the jamb ahead and stood for ever.
TEST(FollowController, GetsRoundADoorJambToACuratorWaitingBehindIt) {
  // A wall at x = 1.5 with a 1.2 m door (y from −0.6 to 0.6); the robot starts at the origin.
  const std::vector<Segment> walls = {
      {{1.5, 0.6}, {1.5, 6.0}}, {{1.5, -6.0}, {1.5, -0.6}}, {{6.0, -6.0}, {6.0, 6.0}}};
  bool glitched = false;
  // One scan that sees neither wall nor jamb while the robot approaches the door.
  const auto run = followThroughDoor(
      walls, {{0.9, 0.0}, {2.1, 0.0}, {2.2, 2.0}}, {},
      [](const DoorRun& r) { return r.robot.x() > 1.8 && (r.robot.translation() - r.her).norm() < 2.0; },
      [&](const DoorRun& r, bool last_leg) {
        const bool now = !glitched && last_leg && r.robot.x() > 0.6;
        glitched |= now;
        return now;
      });
  EXPECT_TRUE(glitched);
  EXPECT_TRUE(run.through) << "stuck at " << run.robot.x() << ", " << run.robot.y() << " heading "
                           << run.robot.theta() << ", she is at " << run.her.x() << ", " << run.her.y();
  EXPECT_GT(run.min_clearance, 0.05);  // never touched the jamb
}

// The museum's survey tour (session 16): the robot came at room E's door from the side, cut
// the corner and stood with the east jamb beside its front, while she waited in the corridor
// beyond, 1.8 m away and 40–70° to its left. Keeping her in view turned it towards her, which
// swung the jamb in front of it (stop); the stop turned it away again, and back, for ever. A
// turn towards her that would swing something in the safety radius ahead is not made.
TEST(FollowController, DoesNotTurnIntoAJambToKeepHerInView) {
  // Room above y = 0, corridor below it (2 m wide); the door from x = −0.6 to 0.6.
  const std::vector<Segment> walls = {
      {{-6.0, 0.0}, {-0.6, 0.0}}, {{0.6, 0.0}, {6.0, 0.0}}, {{-6.0, -2.0}, {6.0, -2.0}}};
  // She walks west along the room, through the door, and east along the corridor.
  const auto run = followThroughDoor(
      walls, {{2.6, 0.9}, {0.0, 0.9}, {0.0, -1.0}, {2.0, -1.0}}, geometry::Pose2(4.3, 1.9, -2.6),
      [](const DoorRun& r) { return r.robot.y() < -0.5 && (r.robot.translation() - r.her).norm() < 2.0; });
  EXPECT_TRUE(run.through) << "stuck at " << run.robot.x() << ", " << run.robot.y() << " heading "
                           << run.robot.theta() << ", she is at " << run.her.x() << ", " << run.her.y();
  EXPECT_GT(run.min_clearance, 0.05);
}

// The museum's guided tour, seed 3 (session 16): she walked off round pedestal B1 and the
// robot, standing before it, lost her. Her trail's free way lay a little to one side of its
// heading; turning to it, it was soon "aligned" enough to stop turning but not enough to
// creep, so it looked towards where she went instead (the other way), and back, for ever.
TEST(FollowController, WhileWaitingTurnsOnToAFreeWayRoundAPedestalAndCreeps) {
  // A 0.5 m pedestal ahead-left of the robot (x 0.5-1.0, y 0.17-0.67).
  const std::vector<Segment> pedestal = {{{0.5, 0.17}, {1.0, 0.17}}, {{1.0, 0.17}, {1.0, 0.67}},
                                         {{1.0, 0.67}, {0.5, 0.67}}, {{0.5, 0.67}, {0.5, 0.17}}};
  // She walks from in front of it to the right of the pedestal and on behind it, where the
  // laser cannot see her.
  const std::vector<Eigen::Vector2d> path = {{1.1, -0.3}, {1.6, -0.35}, {2.0, 0.2}, {2.1, 1.0}};
  FollowController f;
  f.selectTarget(1);
  geometry::Pose2 robot;
  Eigen::Vector2d her = path[0];
  size_t leg = 1;
  double min_clearance = 1e9;
  for (int k = 0; k < 250; ++k) {
    const double t = 0.1 * k;
    if (leg < path.size()) {
      const Eigen::Vector2d to = path[leg] - her;
      her = to.norm() <= 0.08 ? path[leg++] : Eigen::Vector2d(her + 0.08 * to.normalized());
    }
    const bool hidden = leg == path.size();  // behind the pedestal
    const Eigen::Vector2d legs_at = hidden ? Eigen::Vector2d(50.0, 50.0) : her;
    const auto scan = castScan(robot, pedestal, legs_at, t);
    PeopleFrame frame = hidden ? PeopleFrame{} : frameWith(t, her);
    frame.timestamp = t;
    const auto cmd = f.update(frame, scan, robot);
    ASSERT_GE(cmd.linear, 0.0);
    const double th = robot.theta() + 0.5 * 0.1 * cmd.angular;
    robot = geometry::Pose2(robot.x() + 0.1 * cmd.linear * std::cos(th),
                            robot.y() + 0.1 * cmd.linear * std::sin(th), robot.theta() + 0.1 * cmd.angular);
    for (const Segment& s : pedestal)
      min_clearance = std::min(min_clearance, distanceToSegment(robot.translation(), s) - f.options().robot_radius);
  }
  // It crept along her trail, past the pedestal's front, towards where she was last seen.
  EXPECT_GT(robot.x(), 0.6) << "stood at " << robot.x() << ", " << robot.y() << " heading " << robot.theta();
  EXPECT_GT(min_clearance, 0.05);
}
