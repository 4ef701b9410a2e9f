// The evaluator's identity switches follow the CLEAR MOT metrics (Bernardin & Stiefelhagen
// 2008): a person keeps her track while it stays within the match distance, so a second track
// beside her is a false positive, and a switch is counted once, when her track changes.
#include <gtest/gtest.h>

#include "core/people/tracking_evaluator.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

struct Scene {
  TrackingEvaluator evaluator;
  /// One scan: she stands at (2, y) (laser = robot = map origin), and the reported tracks are
  /// at the given laser-frame positions.
  void add(double t, double y, const std::vector<std::pair<int, Eigen::Vector2d>>& tracks) {
    const Eigen::Vector2d her(2.0, y), left(2.0, y + 0.12), right(2.0, y - 0.12);
    const sensors::LaserScan scan = syntheticScan({{left, 0.06}, {right, 0.06}}, 6.0, t);
    sensors::GroundTruth truth;
    truth.timestamp = t;
    truth.people.push_back({0, true, her, Eigen::Vector2d(0, 0.5), left, right});
    PeopleFrame frame;
    frame.timestamp = t;
    for (const auto& [id, at] : tracks) {
      TrackedPerson p;
      p.id = id;
      p.position = p.position_laser = at;
      p.seen = true;
      p.last_seen = t;
      frame.people.push_back(p);
    }
    evaluator.add(frame, scan, truth);
  }
};

}  // namespace

TEST(TrackingEvaluator, ASecondTrackBesideHerNowAndThenNearerIsAFalsePositiveNotASwitch) {
  Scene s;
  // Tracks 1 and 2 both on her, the nearer one alternating every scan.
  for (int k = 0; k < 10; ++k) {
    const double y = 0.05 * k;
    const bool one_nearer = k % 2 == 0;
    s.add(0.1 * k, y, {{1, {2.0 + (one_nearer ? 0.02 : 0.10), y}}, {2, {2.0 - (one_nearer ? 0.10 : 0.02), y}}});
  }
  EXPECT_EQ(s.evaluator.identitySwitchesOf(0), 0);
  EXPECT_EQ(s.evaluator.truePositives(), 10);
  EXPECT_EQ(s.evaluator.falsePositives(), 10);  // the other track, every scan
  // Track 1 ends: her track is now 2, one switch.
  for (int k = 10; k < 15; ++k) s.add(0.1 * k, 0.05 * k, {{2, {1.98, 0.05 * k}}});
  EXPECT_EQ(s.evaluator.identitySwitchesOf(0), 1);
  ASSERT_EQ(s.evaluator.switchList().size(), 1u);
  EXPECT_EQ(s.evaluator.switchList()[0].from_track, 1);
  EXPECT_EQ(s.evaluator.switchList()[0].to_track, 2);
  EXPECT_NEAR(s.evaluator.switchList()[0].timestamp, 1.0, 1e-9);
}

TEST(TrackingEvaluator, HerTrackDriftingAwayHandsHerToTheNearerOne) {
  Scene s;
  // Track 1 on her, track 2 a little farther; then track 1 drifts beyond the match distance.
  for (int k = 0; k < 5; ++k) s.add(0.1 * k, 0.0, {{1, {2.02, 0.0}}, {2, {2.2, 0.0}}});
  for (int k = 5; k < 10; ++k) s.add(0.1 * k, 0.0, {{1, {2.0, 0.6}}, {2, {2.2, 0.0}}});
  EXPECT_EQ(s.evaluator.identitySwitchesOf(0), 1);
  EXPECT_EQ(s.evaluator.truePositives(), 10);
}
