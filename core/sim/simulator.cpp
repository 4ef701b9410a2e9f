#include "core/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>
#include <utility>

#include "core/common/log.h"
#include "core/geometry/segment.h"
#include "core/sim/camera_renderer.h"
#include "core/sim/diff_drive_base.h"
#include "core/sim/giving_way.h"
#include "core/sim/lidar_simulator.h"
#include "core/sim/odometry_model.h"
#include "core/sim/person_walker.h"
#include "core/sim/rng.h"
#include "core/sim/sonar_simulator.h"
#include "core/sim/static_scene.h"

namespace cicerone::sim {
namespace {

// Independent random streams, so that e.g. switching the camera off leaves the lidar noise alone.
enum Stream : std::uint64_t {
  kLidarStream = 1,
  kOdometryStream = 2,
  kInclinometerStream = 3,
  kSonarStream = 4,
  kPeopleStream = 100
};
constexpr double kLegTop = 0.85;
constexpr double kPersonMargin = 0.15;  // m, how close people come to the robot before waiting
/// m people keep off the robot's shell even when they walk round it closely: standing exactly
/// at contact, rounding put a visitor a fraction of a millimetre into the base (map completion,
/// one run in four), and no one leans on a robot.
constexpr double kShellGap = 0.02;
constexpr double kInclinationSigma = 2e-4;  // rad, a flat floor read by a real sensor

PersonBody drawBody(std::uint64_t seed, int id, bool curator) {
  Rng rng(Rng::streamSeed(seed, kPeopleStream + std::uint64_t(id)));
  static const std::uint32_t kClothes[] = {0xb02828, 0x2848a0, 0x287040, 0xc8a030,
                                           0x6a3a8a, 0xd06a20, 0x404048, 0x1e7a80};
  PersonBody b;
  b.leg_radius = 0.5 * rng.uniform(0.10, 0.14);
  b.stance_half_width = 0.5 * rng.uniform(0.20, 0.28);
  b.step_length = rng.uniform(0.60, 0.70);
  b.body_radius = rng.uniform(0.18, 0.22);
  b.height = rng.uniform(1.6, 1.85);
  b.clothing = curator ? 0xa01e3c : kClothes[rng.nextBits() % 8];
  b.trousers = rng.uniform() < 0.5 ? 0x2a2a38 : 0x4a3a2a;
  b.skin = rng.uniform() < 0.5 ? 0xe0b090 : 0x9a6a48;
  return b;
}

struct Person {
  int id;
  bool curator;
  PersonWalker walker;
  double blocked_for = 0.0;  ///< s the robot has stood in her way
  double turning_away = 0.0;  ///< s left to turn towards a detour before the robot blocks again
  double stepping_aside = 0.0;  ///< s left on a side step for another person
  double waiting_for_people = 0.0;  ///< s waited for someone in the way
  double waiting_for_robot = 0.0;   ///< curator: s waited for a robot that does not come
  bool returning = false;           ///< curator: walking back to stand in front of it
  bool replanning = false;          ///< curator: her way back met the robot; a new one is due
  bool turning_robot = false;       ///< curator: turning the robot towards her by hand
  /// curator: where she walked, every kBreadcrumb metres (newest last), for her way back.
  std::deque<Eigen::Vector2d> walked = {};
  /// curator: a detour (a way round someone, back to the robot) has taken her off her tour
  /// since she last set out for its next point.
  bool off_her_way = false;
};

constexpr double kBreadcrumb = 0.25;       // m between the points of her way kept
constexpr std::size_t kBreadcrumbs = 200;  // the last 50 m of it

/// m in front of the robot's edge where a curator who comes back for it stands.
constexpr double kComesBackTo = 0.7;
/// rad/s she turns the robot at with the drive pad, and rad off her bearing at which it faces her.
constexpr double kPadTurnRate = 0.5;
constexpr double kFacesHer = 0.3;

constexpr double kPatienceWithPeople = 2.0;  // s before someone waiting in vain backs off
constexpr double kStrangersApart = 1.0;      // m: a visitor stops no nearer to someone standing
// Someone on a side step waits rather than walk on into a body kContactGap (m) from theirs
// within kContactHorizon (s) at their pace (kSideStepPace, m/s, at least: from standing too).
constexpr double kContactHorizon = 0.6;
constexpr double kContactGap = 0.05;
constexpr double kSideStepPace = 0.6;

constexpr double kPatience = 1.5;  // s a person waits for the robot before walking around it
constexpr double kStandingRobotSeenFrom = 1.4;  // m: she steers round a robot standing in her way
// m: a curator walks round a door frame when the robot is this close behind her (it follows
// her trail); farther, she waits in its sight first.
constexpr double kFollowsRoundCorners = 1.8;

/// A sensor that fires at k / rate for k = 1, 2, ...; exact for rates that divide the step.
struct Schedule {
  double rate = 0.0;
  std::int64_t k = 1;
  bool due(double t) {
    if (!(rate > 0.0)) return false;
    if (t + 1e-9 < double(k) / rate) return false;
    while (double(k) / rate <= t + 1e-9) ++k;
    return true;
  }
};

}  // namespace

struct Simulator::Impl {
  World world;
  SimulatorOptions options;
  StaticScene scene;
  DiffDriveBase base;
  OdometryModel odometry;
  LidarSimulator lidar;
  SonarSimulator sonar;
  std::unique_ptr<CameraRenderer> camera;
  Rng inclinometer_rng;
  std::vector<Person> people;
  std::vector<CuratorCommand> said_again;  ///< the curator's FOLLOW after she came back
  int comebacks = 0;
  std::int64_t steps = 0;
  double time = 0.0;
  bool collision = false;
  double last_odometry_time = 0.0;
  Schedule odometry_schedule, truth_schedule, inclinometer_schedule, lidar_schedule,
      sonar_schedule, camera_schedule;

  Impl(World w, SimulatorOptions o)
      : world(std::move(w)),
        options(std::move(o)),
        scene(world),
        base(options.robot, world.robot_start),
        odometry(options.robot, options.odometry_error,
                 Rng::streamSeed(options.seed, kOdometryStream)),
        lidar(options.lidar, Rng::streamSeed(options.seed, kLidarStream)),
        sonar(options.sonar, Rng::streamSeed(options.seed, kSonarStream)),
        inclinometer_rng(Rng::streamSeed(options.seed, kInclinometerStream)) {
    if (!(options.physics_dt > 0.0)) options.physics_dt = 0.01;
    if (options.camera.enabled)
      camera = std::make_unique<CameraRenderer>(world, scene, options.camera);
    const Walk* tour = world.findTour(options.tour);
    if (!tour && !world.tours.empty()) {
      log::warning("simulator: no tour named \"", options.tour, "\" in ", world.name, "; using \"",
                   world.tours.front().name, "\"");
      tour = &world.tours.front();
    }
    people.push_back({0, true,
                      PersonWalker(tour ? *tour : Walk{}, world.curator_start,
                                   drawBody(options.seed, 0, true), false)});
    people.back().walker.setWaitAfterNodeCommands(options.curator_waits_for_look_around);
    if (options.visitors) {
      for (const Walk& v : world.visitors) {
        if (v.waypoints.empty()) continue;  // nowhere to appear (the loader never gives this)
        const int id = int(people.size());
        people.push_back({id, false,
                          PersonWalker(v, v.waypoints.front().position,
                                       drawBody(options.seed, id, false), !v.loop)});
      }
    }
    odometry_schedule.rate = options.odometry_rate_hz;
    truth_schedule.rate = options.ground_truth_rate_hz;
    inclinometer_schedule.rate = options.inclinometer_rate_hz;
    lidar_schedule.rate = options.lidar.rate_hz;
    sonar_schedule.rate = options.sonar.enabled ? options.sonar.rate_hz : 0.0;
    camera_schedule.rate = camera ? options.camera.rate_hz : 0.0;
  }

  /// How far the robot's disc at p would overlap walls, obstacles or people (<= 0: free).
  double penetration(const Eigen::Vector2d& p) const {
    const double r = options.robot.radius;
    double worst = r - scene.clearance(p, r + 0.05, options.robot.height);
    for (const Person& person : people) {
      if (!person.walker.present()) continue;
      const double gap = (p - person.walker.position()).norm() - person.walker.body().body_radius;
      worst = std::max(worst, r - gap);
    }
    return worst;
  }

  /// A person the robot keeps blocking steps around it: beside it, then past it, on the freer side.
  bool inSight(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
    const Eigen::Vector2d d = to - from;
    const double n = d.norm();
    if (n < 1e-6) return true;
    return scene.castRay(from, d / n, n, kLegTop * 0.5, false).kind == RayHit::Kind::None;
  }

  /// `from_afar`: she is still some way off (a robot standing in her way): she steers round it
  /// on a diagonal, without the step to the side.
  bool walkAround(Person& p, const Eigen::Vector2d& robot, bool from_afar = false) {
    const Eigen::Vector2d h(std::cos(p.walker.heading()), std::sin(p.walker.heading()));
    const Eigen::Vector2d n(-h.y(), h.x());
    const double body = p.walker.body().body_radius;
    double best = -1.0;
    std::vector<Eigen::Vector2d> via;
    // As wide a berth as the room allows, but wide enough not to brush the robot: first a step
    // to the side where she stands (not a diagonal that cuts in towards the robot), then past
    // it. Between her and a wall she leaves a little less room than she gives the robot.
    const double before = std::min(-0.2, (p.walker.position() - robot).dot(h));
    for (double extra : {0.45, 0.3, 0.2, 0.12}) {
      const double side = options.robot.radius + body + extra;
      for (double s : {1.0, -1.0}) {
        const Eigen::Vector2d line = robot + s * side * n;
        const Eigen::Vector2d step = line + before * h, a = line - 0.2 * h, b = line + 0.8 * h;
        const double room = std::min({from_afar ? 1.0 : scene.clearance(step, 1.0, kLegTop),
                                      scene.clearance(a, 1.0, kLegTop), scene.clearance(b, 1.0, kLegTop)});
        if (room > body + 0.08 && room > best &&
            (!from_afar || walkableWay(p.walker.position(), a, body))) {
          best = room;
          via = from_afar ? std::vector<Eigen::Vector2d>{a, b} : std::vector<Eigen::Vector2d>{step, a, b};
        }
      }
      if (!via.empty()) break;
    }
    if (via.empty()) return false;
    p.walker.detour(via);
    return true;
  }

  /// m between the robot's centre and hers when her body touches its shell (kShellGap).
  double touchingRobot(const Person& p) const {
    return options.robot.radius + p.walker.body().body_radius + kShellGap;
  }
  /// Her body walking straight from a to b keeps off the robot's shell.
  bool clearOfRobot(const Person& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return geometry::Segment2{a, b}.distanceTo(base.pose().translation()) >= touchingRobot(p);
  }

  /// A body of radius `clear` walks straight from a to b without touching walls or obstacles.
  bool walkableWay(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clear) const {
    const int n = 1 + int((b - a).norm() / 0.05);
    for (int i = 0; i <= n; ++i) {
      if (scene.clearance(a + (b - a) * (double(i) / n), clear + 0.05, kLegTop) < clear) return false;
    }
    return true;
  }

  Walkable walkable() const {
    return [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clear) {
      return walkableWay(a, b, clear);
    };
  }

  static WalkerState stateOf(const PersonWalker& w) {
    return {w.position(), w.velocity(), w.body().body_radius};
  }

  /// A side step round someone: walked via these points, with no new one for 2 s.
  static void stepAside(Person& p, const std::vector<Eigen::Vector2d>& via) {
    p.walker.detour(via);
    p.stepping_aside = 2.0;
  }

  /// Steps 0.7 m back from `from` where the room allows (false: boxed in). For someone the robot
  /// blocks with no way round it (a doorway), and someone waiting in vain for a person, so that
  /// neither waits for the other for ever.
  bool backAwayFrom(Person& p, const Eigen::Vector2d& from) {
    // (Nor back into the robot: someone backing off from a person beside it.)
    const auto clear = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r) {
      return walkableWay(a, b, r) && clearOfRobot(p, a, b);
    };
    const auto via = backOff(stateOf(p.walker), from, 0.7, clear);
    if (via.empty()) return false;
    p.walker.detour(via);
    return true;
  }

  /// Visitors give way to the people around them (giving_way.h); the curator, who keeps to
  /// her tour, only waits for someone standing right in front of her.
  bool waitsForPeople(Person& p, double dt) {
    if (!p.walker.present() || p.walker.pausing()) return false;
    std::vector<WalkerState> others;
    for (const Person& q : people) {
      if (&q != &p && q.walker.present()) others.push_back(stateOf(q.walker));
    }
    const WalkerState me = stateOf(p.walker);
    const Eigen::Vector2d facing(std::cos(p.walker.heading()), std::sin(p.walker.heading()));
    // Side steps go along the way she is about to walk, not the way she faces (a visitor who
    // stood looking at a painting turns to walk on).
    const Eigen::Vector2d ahead = p.walker.wayAhead();
    const double way = std::atan2(ahead.y(), ahead.x());
    p.stepping_aside = std::max(0.0, p.stepping_aside - dt);
    // A side step is planned round one person; nobody walks on into somebody else meanwhile.
    const WalkerState* bumped =
        p.stepping_aside > 0.0
            ? walksInto(me, ahead, std::max(p.walker.velocity().norm(), kSideStepPace), others, kContactHorizon, kContactGap)
            : nullptr;
    if (p.curator) {
      const auto in_front = std::find_if(others.begin(), others.end(), [&](const WalkerState& q) {
        const Eigen::Vector2d d = q.position - me.position;
        const double lateral = std::abs(facing.x() * d.y() - facing.y() * d.x());
        return facing.dot(d) > 0.0 && d.norm() < me.body_radius + q.body_radius + 0.25 &&
               lateral < me.body_radius + q.body_radius;
      });
      if (bumped) return !lostPatience(p, bumped->position, dt);
      if (in_front == others.end()) {
        p.waiting_for_people = 0.0;
        return false;
      }
      // Someone standing in her way (waiting for her, with no room to step aside): she walks
      // round them. Someone walking on: she waits a moment.
      if (in_front->velocity.norm() < 0.15 && p.stepping_aside <= 0.0) {
        const GivingWay g = giveWay(me, way, {*in_front}, walkable());
        if (g.kind == GivingWay::Kind::StepAside) {
          stepAside(p, g.via);
          return false;
        }
      }
      return p.stepping_aside <= 0.0 && !lostPatience(p, in_front->position, dt);
    }
    // A visitor on its way to look at something waits a little way off while someone else
    // stands there (people do not stop at arm's length of a stranger).
    const Waypoint* next = p.walker.walkingTo();
    if (next && next->pause > 0.0) {
      const double to_stop = (next->position - me.position).norm();
      const bool taken = std::any_of(others.begin(), others.end(), [&](const WalkerState& q) {
        return (q.position - next->position).norm() < kStrangersApart;
      });
      if (taken && to_stop < kStrangersApart + 1.0 && to_stop > kStrangersApart * 0.5) return true;
    }
    if (bumped) return !lostPatience(p, bumped->position, dt);
    if (p.stepping_aside > 0.0) return false;
    // Visitors give way to the robot as to a person (and keep out of its way early, rather than
    // brushing past it and waiting when it is already in front of them).
    const geometry::Pose2& robot = base.pose();
    others.push_back({robot.translation(),
                      base.linear() * Eigen::Vector2d(std::cos(robot.theta()), std::sin(robot.theta())),
                      options.robot.radius});
    const GivingWay g = giveWay(me, way, others, walkable());
    if (g.kind == GivingWay::Kind::StepAside) stepAside(p, g.via);
    if (g.kind != GivingWay::Kind::Wait) {
      p.waiting_for_people = 0.0;
      return false;
    }
    return !lostPatience(p, g.from, dt);
  }

  /// Counts the wait; after kPatienceWithPeople the walker backs off from the person it waits
  /// for (true: it does, so it walks now).
  bool lostPatience(Person& p, const Eigen::Vector2d& from, double dt) {
    p.waiting_for_people += dt;
    if (p.waiting_for_people < kPatienceWithPeople) return false;
    p.waiting_for_people = 0.0;
    if (!backAwayFrom(p, from)) return false;
    p.stepping_aside = 2.0;
    return true;
  }

  /// The way on from where the curator stands (`onward` from there), or else back along her
  /// breadcrumbs, newest first, to the first one from which `onward` finds a way, then that
  /// way: a curator goes back through the door she came by. None when her trail back runs
  /// through the robot.
  template <class Onward>
  std::optional<std::vector<Eigen::Vector2d>> theWaySheCame(const Person& p, Onward onward) const {
    if (auto direct = onward(p.walker.position())) return direct;
    std::vector<Eigen::Vector2d> back;
    for (auto it = p.walked.rbegin(); it != p.walked.rend(); ++it) {
      // Her trail without its loops (she walked to and fro round the robot): back at a place
      // already on her way back, she leaves out the loop in between.
      const auto near = [&](const Eigen::Vector2d& q) { return (q - *it).norm() < kBreadcrumb; };
      if (near(p.walker.position())) {
        back.clear();
        continue;
      }
      if (const auto again = std::find_if(back.begin(), back.end(), near); again != back.end()) {
        back.erase(again + 1, back.end());
        continue;
      }
      // (Not through the robot: it may stand on her trail now.)
      if (!clearOfRobot(p, back.empty() ? p.walker.position() : back.back(), *it)) return std::nullopt;
      back.push_back(*it);
      if (auto rest = onward(*it)) {
        back.insert(back.end(), rest->begin(), rest->end());
        return back;
      }
    }
    return std::nullopt;
  }

  /// A curator kept waiting by the robot (`waiting`: it does not come after her, or it stands
  /// in her way) for curator_returns_after walks to stand in front of it, then presses FOLLOW
  /// again. True while she walks there (she does not wait for the robot meanwhile).
  bool comesBackIfForgotten(Person& p, bool waiting, double dt) {
    if (!(options.curator_returns_after > 0.0)) return false;
    if (p.turning_robot) {
      // She holds the drive pad's turn until the robot faces her, then presses FOLLOW (and
      // clicks herself in the lidar view).
      const Eigen::Vector2d to_her = p.walker.position() - base.pose().translation();
      const double off = geometry::angleDiff(std::atan2(to_her.y(), to_her.x()), base.pose().theta());
      CuratorCommand said;
      if (std::abs(off) > kFacesHer) {
        said.kind = CuratorCommand::Kind::TurnRobot;
        said.turn_rate = std::clamp(off, -kPadTurnRate, kPadTurnRate);
      } else {
        p.turning_robot = false;
        said.kind = CuratorCommand::Kind::Follow;
        said.label = "again";
      }
      said_again.push_back(said);
      return false;
    }
    if (p.returning) {
      if (p.walker.detouring()) return true;
      p.returning = false;
      CuratorCommand again;
      again.kind = CuratorCommand::Kind::Follow;
      again.label = "again";
      said_again.push_back(again);
      return false;
    }
    p.waiting_for_robot = waiting && !p.walker.pausing() ? p.waiting_for_robot + dt : 0.0;
    if (p.waiting_for_robot < options.curator_returns_after) return false;
    p.waiting_for_robot = 0.0;
    const geometry::Pose2& r = base.pose();
    // From `start` to `to`, `bearing` off the robot's heading: round the robot, not through it
    // (from beside it an arc about it), only a way she can walk and a place the robot sees;
    // else nothing.
    auto wayFrom = [&](const Eigen::Vector2d& start, const Eigen::Vector2d& to,
                       double bearing) -> std::optional<std::vector<Eigen::Vector2d>> {
      std::vector<Eigen::Vector2d> via;
      const double around = options.robot.radius + p.walker.body().body_radius + 0.25;
      const Eigen::Vector2d from = start - r.translation();
      const Eigen::Vector2d way = to - start;
      const double along = std::clamp(-from.dot(way) / std::max(way.squaredNorm(), 1e-9), 0.0, 1.0);
      if ((from + along * way).norm() < around) {
        const double a0 = std::atan2(from.y(), from.x());
        const double turn = geometry::angleDiff(r.theta() + bearing, a0);
        const int n = 1 + int(std::abs(turn) / (std::numbers::pi / 4));
        for (int k = 0; k <= n; ++k) {
          const double a = a0 + turn * double(k) / n;
          via.push_back(r.translation() + around * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
      }
      via.push_back(to);
      Eigen::Vector2d at = start;
      for (const auto& v : via) {
        if (!walkableWay(at, v, p.walker.body().body_radius)) return std::nullopt;
        at = v;
      }
      if (!inSight(r.translation(), to)) return std::nullopt;
      return via;
    };
    // Where she stands: 0.7 m in front of it, or, with something there (it faces a pedestal,
    // a bench or a wall), a little to a side or nearer, still where FOLLOW takes a person
    // (within 1 m of its front, ±60°). Straight there; else back the way she came (through the door
    // she went through) to the first place from which it is, as a curator who lost her robot
    // round a corner does.
    std::optional<std::vector<Eigen::Vector2d>> found;
    for (const double ahead : {kComesBackTo, 0.5, 0.35}) {
      for (const double bearing : {0.0, 0.35, -0.35, 0.7, -0.7}) {
        const Eigen::Vector2d to =
            r.translation() + (options.robot.radius + ahead) *
                                  Eigen::Vector2d(std::cos(r.theta() + bearing), std::sin(r.theta() + bearing));
        if (scene.clearance(to, 1.0, kLegTop) < p.walker.body().body_radius + 0.05) continue;
        found = theWaySheCame(p, [&](const Eigen::Vector2d& from) { return wayFrom(from, to, bearing); });
        if (found) break;
      }
      if (found) break;
    }
    if (!found) {
      // No way to a place in front of it (it stands in a doorway facing away from her): she
      // turns it on the spot towards her with the drive pad, as a curator at the laptop does.
      p.turning_robot = true;
      ++comebacks;
      return false;
    }
    const std::vector<Eigen::Vector2d>& via = *found;
    p.walker.detour(via);
    p.returning = true;
    if (!std::exchange(p.replanning, false)) ++comebacks;
    return true;
  }

  /// A curator taken off her tour (she came back for the robot, or walked round someone)
  /// whose straight way on to her tour's next point crosses a wall walks back the way she came
  /// (through the door she came by) to the first place from which it does not, then on.
  void backOnHerWay(Person& p) {
    const Waypoint* next = p.walker.walkingTo();
    if (!next) return;
    const double body = p.walker.body().body_radius;
    const auto way = theWaySheCame(p, [&](const Eigen::Vector2d& from) -> std::optional<std::vector<Eigen::Vector2d>> {
      if (walkableWay(from, next->position, body)) return std::vector<Eigen::Vector2d>{};
      return std::nullopt;
    });
    if (way && !way->empty()) p.walker.detour(*way);
  }

  void physics(double dt) {
    const double t_next = double(steps + 1) * dt;
    const Eigen::Vector2d robot = base.pose().translation();
    for (Person& p : people) {
      // The robot that follows her stands on a point of her way (it parked in a door's mouth):
      // she walks on past it to the next one, instead of round it for ever to reach a point it
      // covers. (Only a curator leading the robot: it is there because it follows her.)
      const double covered = options.robot.radius + p.walker.body().body_radius + kPersonMargin;
      if (p.curator && options.curator_waits_beyond > 0.0 && p.walker.present())
        p.walker.passCoveredWaypoint(robot, covered, covered + 0.5, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
          return walkableWay(a, b, p.walker.body().body_radius);
        });
      const bool waits_for_people = waitsForPeople(p, dt);
      // People do not walk through the robot: one about to bump into it waits.
      const Eigen::Vector2d to_robot = robot - p.walker.position();
      const Eigen::Vector2d facing(std::cos(p.walker.heading()), std::sin(p.walker.heading()));
      // A curator leading the robot waits for it when it falls behind, or before she would step
      // out of its sight (round a door frame).
      bool lagging = p.curator && options.curator_waits_beyond > 0.0 && p.walker.present() &&
                     (to_robot.norm() > options.curator_waits_beyond ||
                      (to_robot.norm() > kFollowsRoundCorners &&
                       !inSight(robot, p.walker.position() + 0.4 * facing)));
      // The robot is ahead of her and her straight way would touch it (walking round it is not
      // blocked).
      const bool on_her_way =
          p.walker.present() && facing.dot(to_robot) > 0.0 &&
          std::abs(facing.x() * to_robot.y() - facing.y() * to_robot.x()) <
              options.robot.radius + p.walker.body().body_radius + 0.05;
      bool in_its_way =
          on_her_way && to_robot.norm() < options.robot.radius + p.walker.body().body_radius + kPersonMargin;
      // A robot standing in her way is walked round from afar, as people steer round a
      // pillar; only one that moves is waited for when she comes up to it (it may be about to
      // clear the way). Not on her way back to its front (comesBackIfForgotten plans that), nor
      // when she stops before reaching it (her last point, 0.7 m in front of it).
      const bool robot_driving = std::abs(base.linear()) >= 0.02;
      const bool robot_standing = !robot_driving && std::abs(base.angular()) < 0.05;
      const Waypoint* stop = p.walker.walkingTo();
      const bool stops_short = stop && (stop->position - p.walker.position()).norm() <
                                           to_robot.norm() - options.robot.radius - p.walker.body().body_radius;
      if (robot_standing && on_her_way && !in_its_way && !lagging && !p.returning && !stops_short &&
          !p.walker.detouring() && !p.walker.pausing() && p.walker.velocity().norm() > 0.1 &&
          to_robot.norm() < kStandingRobotSeenFrom)
        walkAround(p, robot, true);
      // A curator kept waiting by the robot, behind her or in her way, comes back for it.
      // On her way back she walks round a standing robot (her way is planned round it), but,
      // like everybody, waits for one that drives in her way (the guided tour's seed 6: the
      // robot, following a visitor, crept on into her as she walked back to it). Not for one
      // turning on the spot: a robot that lost her looks round for her so (seed 7 waited on).
      if (p.curator && comesBackIfForgotten(p, lagging || in_its_way, dt)) {
        lagging = false;
        in_its_way = in_its_way && robot_driving;
      }
      const bool blocked = lagging || in_its_way;
      p.turning_away = std::max(0.0, p.turning_away - dt);
      p.blocked_for = blocked && !lagging ? p.blocked_for + dt : 0.0;
      if (p.blocked_for > kPatience) {
        if (walkAround(p, robot)) {
          p.turning_away = 1.0;
        } else if (!p.curator && backAwayFrom(p, robot)) {
          p.turning_away = 1.5;
        }
        p.blocked_for = 0.0;
      }
      const bool hold = waits_for_people || (blocked && (lagging || p.turning_away <= 0.0));
      // Whatever she was doing (walking round it, stepping aside), nobody steps into the
      // robot: a step that would bring her body within kShellGap of its disc is not taken; she
      // stands. Only someone within a step of it is kept to undo the step (a walker copy is
      // not free).
      const double touching = touchingRobot(p);
      const double was = to_robot.norm();
      std::optional<PersonWalker> before;
      // (A step is her speed times dt; 1 m/s more covers any speeding up within it.)
      if (!hold && was < touching + (p.walker.velocity().norm() + 1.0) * dt + 0.05) before = p.walker;
      p.walker.update(t_next, dt, hold);
      if (p.curator && (p.walked.empty() || (p.walker.position() - p.walked.back()).norm() >= kBreadcrumb)) {
        p.walked.push_back(p.walker.position());
        if (p.walked.size() > kBreadcrumbs) p.walked.pop_front();
      }
      // (Once back in front of the robot she first presses FOLLOW: not while still returning.)
      if (p.curator && p.walker.detouring()) {
        p.off_her_way = true;
      } else if (p.curator && p.off_her_way && !p.returning) {
        p.off_her_way = false;
        backOnHerWay(p);
      }
      if (before && (p.walker.position() - robot).norm() < std::min(touching, was)) {
        p.walker = *before;
        p.walker.update(t_next, dt, true);
        // A curator on her way back to the robot's front plans her way round it again, from
        // where she stands now (it turned or crept since).
        if (p.returning) {
          p.returning = false;
          p.replanning = true;
          p.waiting_for_robot = options.curator_returns_after;
        }
      }
    }

    base.accelerate(dt);
    const geometry::Pose2 next = base.predict(dt);
    const double now = penetration(base.pose().translation());
    const double then = penetration(next.translation());
    // Stop when the next pose overlaps; moving out of an overlap (someone walked into us) is fine.
    const bool blocked = then > 0.0 && then >= now - 1e-9 &&
                         (next.translation() - base.pose().translation()).norm() > 0.0;
    if (blocked) {
      base.stop();
      collision = true;
    } else {
      odometry.addMotion(base.linear() * dt, base.angular() * dt);
      base.moveTo(next);
      collision = then > 0.0;
    }
    ++steps;
    time = double(steps) * dt;
  }

  sensors::GroundTruth truth() const {
    sensors::GroundTruth g;
    g.timestamp = time;
    g.robot = base.pose();
    g.robot_in_collision = collision;
    for (const Person& p : people) {
      if (!p.walker.present()) continue;
      sensors::GroundTruth::Person gp;
      gp.id = p.id;
      gp.is_curator = p.curator;
      gp.position = p.walker.position();
      gp.velocity = p.walker.velocity();
      gp.left_leg = p.walker.leftLeg();
      gp.right_leg = p.walker.rightLeg();
      g.people.push_back(gp);
    }
    return g;
  }

  std::vector<Circle> legsAt(double z) const {
    std::vector<Circle> legs;
    if (z > kLegTop) return legs;
    for (const Person& p : people) {
      if (!p.walker.present()) continue;
      const double r = p.walker.body().leg_radius;
      legs.push_back({p.walker.leftLeg(), r, kLegTop});
      legs.push_back({p.walker.rightLeg(), r, kLegTop});
    }
    return legs;
  }

  std::vector<Solid> peopleSolids() const {
    std::vector<Solid> out;
    auto colour = [](std::uint32_t c) {
      static const char* kHex = "0123456789abcdef";
      std::string s = "#";
      for (int shift = 20; shift >= 0; shift -= 4) s += kHex[(c >> shift) & 0xf];
      return s;
    };
    for (const Person& p : people) {
      if (!p.walker.present()) continue;
      const PersonBody& b = p.walker.body();
      for (const Eigen::Vector2d& leg : {p.walker.leftLeg(), p.walker.rightLeg()}) {
        out.push_back(
            {Solid::Shape::Circle, leg, b.leg_radius, {}, 0.0, kLegTop, colour(b.trousers), -1});
      }
      const double neck = b.height - 0.24;
      out.push_back({Solid::Shape::Circle,
                     p.walker.position(),
                     b.body_radius,
                     {},
                     kLegTop,
                     neck,
                     colour(b.clothing),
                     -1});
      out.push_back(
          {Solid::Shape::Circle, p.walker.position(), 0.1, {}, neck, b.height, colour(b.skin), -1});
    }
    return out;
  }

  void emit(std::vector<sensors::Message>& out) {
    if (odometry_schedule.due(time)) {
      sensors::Odometry o;
      o.timestamp = time;
      o.pose = odometry.pose();
      odometry.takeVelocities(time - last_odometry_time, o.linear_velocity, o.angular_velocity);
      last_odometry_time = time;
      out.emplace_back(o);
    }
    if (truth_schedule.due(time)) out.emplace_back(truth());
    if (inclinometer_schedule.due(time)) {
      sensors::Inclination inc;
      inc.timestamp = time;
      inc.roll = kInclinationSigma * inclinometer_rng.gaussian();
      inc.pitch = kInclinationSigma * inclinometer_rng.gaussian();
      out.emplace_back(inc);
    }
    // The ring before the scan: the controller that runs on the scan hears this cycle's echoes.
    if (sonar_schedule.due(time))
      out.emplace_back(sonar.ring(scene, base.pose(), legsAt(options.sonar.mount_height), time));
    if (lidar_schedule.due(time)) {
      out.emplace_back(lidar.scan(scene, base.pose(), legsAt(options.lidar.mount_height), time,
                                  odometry.pose()));
    }
    if (camera_schedule.due(time)) {
      sensors::CameraFrame f;
      f.timestamp = time;
      f.intrinsics = options.camera.intrinsics;
      f.T_base_camera = camera->baseToCamera();
      f.image = camera->render(base.pose(), peopleSolids());
      out.emplace_back(std::move(f));
    }
  }
};

Simulator::Simulator(World world, SimulatorOptions options)
    : impl_(std::make_unique<Impl>(std::move(world), std::move(options))) {}

Simulator::~Simulator() = default;

void Simulator::setCommand(const sensors::VelocityCommand& command) {
  impl_->base.setCommand(command);
}

void Simulator::step(std::vector<sensors::Message>& out) {
  impl_->physics(impl_->options.physics_dt);
  impl_->emit(out);
}

double Simulator::time() const { return impl_->time; }

bool Simulator::tourFinished() const { return impl_->people.front().walker.finished(); }

std::vector<CuratorCommand> Simulator::takeCuratorCommands() {
  auto said = impl_->people.front().walker.takeCommands(time());
  said.insert(said.end(), impl_->said_again.begin(), impl_->said_again.end());
  impl_->said_again.clear();
  return said;
}

int Simulator::curatorComebacks() const { return impl_->comebacks; }

const World& Simulator::world() const { return impl_->world; }

const SimulatorOptions& Simulator::options() const { return impl_->options; }

sensors::GroundTruth Simulator::groundTruth() const { return impl_->truth(); }

}  // namespace cicerone::sim
