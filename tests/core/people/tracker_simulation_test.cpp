#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <string>

#include "core/people/offline_tracks.h"
#include "core/people/people_tracker.h"
#include "core/people/tracking_evaluator.h"
#include "core/sim/simulator.h"

using namespace cicerone;
using namespace cicerone::people;

namespace {

sim::World museum() {
  auto w = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/museum.json");
  EXPECT_TRUE(w.ok());
  return w.value();
}

/// The tracker scored as live FOLLOW sees it, and as `cicerone-cli people` reports a log
/// (offline: people also at the scans that saw them before they were confirmed).
struct Scores {
  TrackingEvaluator online, offline;
};

/// Runs the simulator with the robot at `start`, standing or driving `command`, and scores the
/// tracker against the simulator's ground truth.
Scores run(sim::World world, const geometry::Pose2& start, double seconds,
           sensors::VelocityCommand command = {}, std::uint64_t seed = 1, const std::string& tour = "") {
  world.robot_start = start;
  sim::SimulatorOptions o;
  o.camera.enabled = false;
  o.seed = seed;
  o.tour = tour;
  sim::Simulator simulator(world, o);
  simulator.setCommand(command);
  PeopleTracker tracker;
  OfflineTracks offline;
  Scores scores;
  scores.online.keepSamples(true);
  scores.offline.keepSamples(true);
  std::deque<std::pair<sensors::LaserScan, sensors::GroundTruth>> held;  // in step with offline
  auto score_offline = [&](const PeopleFrame& frame) {
    scores.offline.add(frame, held.front().first, held.front().second);
    held.pop_front();
  };
  geometry::Pose2 odom;
  std::vector<sensors::Message> out;
  // Each scan is scored against the ground truth of its own instant. A step emits the truth
  // before the scan; pairing a scan with the next truth instead scored every walker 0.1 s
  // (about 0.1 m) ahead of where the laser saw her (sessions 4-11).
  std::optional<sensors::GroundTruth> truth;
  while (simulator.time() < seconds) {
    out.clear();
    simulator.step(out);
    for (auto& m : out) {
      if (auto* od = std::get_if<sensors::Odometry>(&m)) odom = od->pose;
      if (auto* g = std::get_if<sensors::GroundTruth>(&m)) truth = *g;
      if (auto* s = std::get_if<sensors::LaserScan>(&m)) {
        if (!truth || std::abs(truth->timestamp - s->timestamp) > 1e-9) {
          ADD_FAILURE() << "no ground truth at the scan's time " << s->timestamp;
          continue;
        }
        const PeopleFrame& frame = tracker.update(*s, odom);
        scores.online.add(frame, *s, *truth);
        held.emplace_back(*s, *truth);
        for (const auto& due : offline.push(frame)) score_offline(due);
      }
    }
  }
  for (const auto& due : offline.finish()) score_offline(due);
  return scores;
}

void print(const char* name, const TrackingEvaluator& e) {
  std::printf(
      "%s: precision %.4f recall %.4f (tp %ld fp %ld fn %ld) error mean %.4f rms %.3f "
      "switches %d over %.1f m\n",
      name, e.precision(), e.recall(), e.truePositives(), e.falsePositives(), e.falseNegatives(),
      e.meanPositionError(), e.rmsPositionError(), e.identitySwitches(), e.trackedDistance());
  // Where the false people were, one line per track (first sighting, count).
  std::map<int, std::pair<TrackingEvaluator::FalsePositive, int>> by_track;
  for (const auto& f : e.falsePositiveList()) {
    auto [it, fresh] = by_track.try_emplace(f.track_id, f, 0);
    ++it->second.second;
  }
  for (const auto& [id, first_count] : by_track) {
    const auto& [f, count] = first_count;
    std::printf("  false person: track %d at (%.2f, %.2f), t %.1f s, %d scans\n", id,
                f.position.x(), f.position.y(), f.timestamp, count);
  }
}

/// Where the misses and the error are: by legs in view and her speed, and the longest misses.
void printBreakdown(const TrackingEvaluator& e) {
  struct Group {
    long n = 0, missed = 0;
    double error = 0;
  };
  std::map<std::string, Group> groups;
  for (const auto& s : e.samples()) {
    const std::string key = std::to_string(s.legs_visible) + " legs, " + (s.speed < 0.1 ? "standing" : s.speed < 0.5 ? "slow" : "walking") +
                            (s.range < 3 ? ", <3 m" : ", 3-6 m");
    Group& g = groups[key];
    ++g.n;
    if (s.track_id == 0) ++g.missed;
    else g.error += s.error;
  }
  for (const auto& [k, g] : groups)
    std::printf("    %-28s %6ld scans, missed %5.1f %%, error %.3f m\n", k.c_str(), g.n, 100.0 * double(g.missed) / double(g.n),
                g.n > g.missed ? g.error / double(g.n - g.missed) : 0.0);
  if (std::getenv("CICERONE_TRACKER_SAMPLES"))
    for (const auto& s : e.samples())
      std::printf("    sample t %.1f person %d legs %d track %d (legs %d) truth (%.2f %.2f) report (%.2f %.2f) error %.3f speed %.2f\n",
                  s.timestamp, s.true_id, s.legs_visible, s.track_id, s.report_legs, s.truth_laser.x(), s.truth_laser.y(),
                  s.report_laser.x(), s.report_laser.y(), s.error, s.speed);
  // Runs of misses per person longer than 0.5 s.
  std::map<int, std::pair<double, double>> open;
  std::map<int, double> last_t;
  auto flush = [&](int id) {
    auto it = open.find(id);
    if (it == open.end()) return;
    if (it->second.second - it->second.first >= 0.5)
      std::printf("    person %d missed %.1f-%.1f s\n", id, it->second.first, it->second.second);
    open.erase(it);
  };
  for (const auto& s : e.samples()) {
    if (last_t.count(s.true_id) && s.timestamp - last_t[s.true_id] > 0.35) flush(s.true_id);
    last_t[s.true_id] = s.timestamp;
    if (s.track_id == 0) {
      auto [it, fresh] = open.try_emplace(s.true_id, s.timestamp, s.timestamp);
      it->second.second = s.timestamp;
    } else {
      flush(s.true_id);
    }
  }
  for (auto it = open.begin(); it != open.end();) flush((it++)->first);
}

void print(const char* name, const Scores& s) {
  print((std::string(name) + " (online)").c_str(), s.online);
  print((std::string(name) + " (offline)").c_str(), s.offline);
  if (std::getenv("CICERONE_TRACKER_BREAKDOWN")) {
    std::printf("  online:\n");
    printBreakdown(s.online);
    std::printf("  offline:\n");
    printBreakdown(s.offline);
  }
}

/// The scene with seeds 1-4, pooled: one seed shows a scene's few people (80-900 scored
/// scans), and which of them the robot glimpses changes with every change to how simulated
/// people walk; four seeds say more about the tracker than any one of them.
Scores runSeeds(const char* name, const sim::World& world, const geometry::Pose2& start,
                double seconds, sensors::VelocityCommand command = {}) {
  Scores pooled;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Scores one = run(world, start, seconds, command, seed);
    print((std::string(name) + ", seed " + std::to_string(seed)).c_str(), one);
    pooled.online += one.online;
    pooled.offline += one.offline;
  }
  std::printf("%s, seeds 1-4 pooled:\n", name);
  print(name, pooled);
  return pooled;
}

}  // namespace

namespace {

/// What reading the log offline must give over the live tracker: everyone it reports live
/// (and more: those seen before they were confirmed), and hardly more false people (a track's
/// tentative scans, reported once it is confirmed, may have been off by more than 0.5 m:
/// room A, seed 4, 2 scans).
void expectOfflineAtLeastAsGood(const Scores& s) {
  EXPECT_GE(s.offline.recall(), s.online.recall());
  EXPECT_GE(s.offline.truePositives(), s.online.truePositives());
  EXPECT_GE(s.offline.precision(), s.online.precision() - 0.01);
}

}  // namespace

// Session 12: each scan is now scored against the truth of its own instant (it was the next
// step's, 0.1 s later), the simulated feet follow someone who creeps, and nobody walks through
// anybody; the scenes are pooled over seeds 1-4 (docs/people.md, "Session 12").
TEST(TrackerSimulation, StandingRobotInTheEntranceHall) {
  const auto e = runSeeds("entrance", museum(), {1.5, 7.5, 0.0}, 120.0);
  // Measured: online 1.000 / 0.986 / 0.068 m, offline 1.000 / 0.999 / 0.057 m.
  EXPECT_GE(e.online.precision(), 0.95);
  EXPECT_GE(e.online.recall(), 0.90);
  EXPECT_LE(e.online.meanPositionError(), 0.10);
  expectOfflineAtLeastAsGood(e);
  EXPECT_GE(e.offline.recall(), 0.90);
  EXPECT_GE(e.offline.precision(), 0.95);
  EXPECT_LE(e.offline.meanPositionError(), 0.10);
}

TEST(TrackerSimulation, StandingRobotAmongChairsAndTheEasel) {
  // Room C has the easel and a chair; room A the table and chairs; visitors walk by.
  const auto c = runSeeds("room c", museum(), {14.0, 3.0, 0.0}, 150.0);
  const auto a = runSeeds("room a", museum(), {6.5, 3.0, 3.14159}, 150.0);
  for (const Scores* s : {&c, &a}) {
    EXPECT_GE(s->online.precision(), 0.95);
    expectOfflineAtLeastAsGood(*s);
    EXPECT_GE(s->offline.precision(), 0.95);
  }
  // Offline (`cicerone-cli people`), the recall target since session 15 (measured 0.928 and
  // 0.941; 0.877 and 0.872 before: a walker at 1.1 m/s split into one track per leg, and a
  // visitor's foot in a chair's clutter cell dropped her track), and the 0.10 m error (room C
  // 0.083 m, room A 0.083 m; 0.143 and 0.109 m before: at the first and last scans of a glimpse
  // through a door the laser sees her leading or trailing leg alone).
  EXPECT_GE(c.offline.recall(), 0.90);
  EXPECT_GE(a.offline.recall(), 0.90);
  EXPECT_LE(c.offline.meanPositionError(), 0.10);
  EXPECT_LE(a.offline.meanPositionError(), 0.10);
  // NOT the recall target live (measured 0.62 and 0.77): most people seen from here are
  // glimpses through a door 5-6 m away, shorter than the motion confirmation.
  EXPECT_GE(c.online.recall(), 0.60);
  EXPECT_GE(a.online.recall(), 0.75);
}

TEST(TrackerSimulation, MovingRobotCompensatesEgoMotion) {
  // Turning on the spot sweeps every static leg-shaped thing across the view. Two things made
  // them people before: table legs coming into view one after the other (their pair's midpoint
  // seemed to walk), and wheel slip (odometry's heading drifts by up to 0.05 rad/s while
  // turning, so a table leg 3 m away moves 0.15 m/s in the odom frame). The heading is now
  // refined by scan alignment, and a candidate must have left a place empty.
  const auto e = runSeeds("turning", museum(), {6.5, 3.0, 0.0}, 60.0, {0.0, 0.0, 0.5});
  EXPECT_GE(e.online.precision(), 0.95);
  expectOfflineAtLeastAsGood(e);
  EXPECT_GE(e.offline.recall(), 0.90);
  EXPECT_LE(e.offline.meanPositionError(), 0.10);  // measured 0.065 m (0.106 before session 15)
}
