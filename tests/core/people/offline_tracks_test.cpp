// Reading a log offline: people reported from before their confirmation, positions fitted over
// a gait cycle, frames out in order after the lag.
#include "core/people/offline_tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace cicerone;
using namespace cicerone::people;

namespace {

/// A frame at time t, the laser at `T_odom_laser`.
PeopleFrame frameAt(double t, const geometry::Pose2& T_odom_laser = {}) {
  PeopleFrame f;
  f.timestamp = t;
  f.T_odom_laser = T_odom_laser;
  return f;
}

/// A confirmed person seen with one leg at `leg` (odom frame).
TrackedPerson seenWithOneLeg(int id, const Eigen::Vector2d& position, const Eigen::Vector2d& leg,
                             const geometry::Pose2& T_odom_laser) {
  TrackedPerson p;
  p.id = id;
  p.position = position;
  p.position_laser = T_odom_laser.inverse() * position;
  p.seen = true;
  p.leg_count = 1;
  p.legs_laser[0] = T_odom_laser.inverse() * leg;
  return p;
}

}  // namespace

TEST(OfflineTracks, FramesComeOutInOrderAfterTheLagAndTheRestAtTheEnd) {
  OfflineTracksOptions o;
  o.lag = 1.05;
  OfflineTracks tracks(o);
  std::vector<double> out;
  for (int i = 0; i < 30; ++i)
    for (const auto& f : tracks.push(frameAt(0.1 * i))) out.push_back(f.timestamp);
  ASSERT_EQ(out.size(), 19u);  // 0.0 … 1.8: older than 1.05 s at t = 2.9
  for (size_t i = 0; i < out.size(); ++i) EXPECT_DOUBLE_EQ(out[i], 0.1 * double(i));
  const auto rest = tracks.finish();
  ASSERT_EQ(rest.size(), 11u);
  EXPECT_DOUBLE_EQ(rest.front().timestamp, 0.1 * 19);
  EXPECT_DOUBLE_EQ(rest.back().timestamp, 0.1 * 29);
}

TEST(OfflineTracks, APersonConfirmedLaterIsReportedAtTheScansThatSawHerBefore) {
  OfflineTracksOptions o;
  o.smoothing_half_window = 0.0;  // positions as measured
  OfflineTracks tracks(o);
  // The robot turns: each scan's laser frame is another one.
  auto laser_at = [](int i) { return geometry::Pose2(0.5, 0.0, 0.1 * i); };
  auto her_at = [](int i) { return Eigen::Vector2d(3.0, -1.0 + 0.08 * i); };
  std::vector<PeopleFrame> out;
  for (int i = 0; i < 10; ++i) {
    PeopleFrame f = frameAt(0.1 * i, laser_at(i));
    if (i == 7) {  // confirmed now, tentative since scan 2 (scan 4 missed her)
      PeopleFrame::Backlog b{5, {}};
      for (int k : {2, 3, 5, 6}) b.samples.push_back({0.1 * k, her_at(k), 2});
      f.newly_confirmed.push_back(b);
    }
    if (i >= 7) f.people.push_back(seenWithOneLeg(5, her_at(i), her_at(i), laser_at(i)));
    for (auto& due : tracks.push(f)) out.push_back(std::move(due));
  }
  for (auto& due : tracks.finish()) out.push_back(std::move(due));
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(tracks.backfilled(), 4);
  for (int i = 0; i < 10; ++i) {
    const PeopleFrame& f = out[size_t(i)];
    const bool expected = i == 2 || i == 3 || i >= 5;
    ASSERT_EQ(f.people.size(), expected ? 1u : 0u) << "scan " << i;
    if (!expected) continue;
    const TrackedPerson& p = f.people[0];
    EXPECT_EQ(p.id, 5);
    EXPECT_TRUE(p.seen);
    // In that scan's own laser frame.
    EXPECT_LT((p.position_laser - laser_at(i).inverse() * her_at(i)).norm(), 1e-9) << "scan " << i;
  }
}

TEST(OfflineTracks, AWalkersPositionIsFittedOverHerStridesNotTheLegSeen) {
  OfflineTracks tracks;  // ±1.25 s, tricube
  // She walks along x at 1 m/s; the laser sees one leg per scan, alternately 0.15 m left and
  // right of her centre (the other hidden), and the causal filter follows the leg it sees.
  const geometry::Pose2 laser(0.0, -3.0, 0.0);
  auto centre = [](int i) { return Eigen::Vector2d(0.05 * i, 0.0); };
  std::vector<PeopleFrame> out;
  for (int i = 0; i < 80; ++i) {
    const Eigen::Vector2d leg = centre(i) + Eigen::Vector2d(0.0, (i / 5) % 2 ? 0.15 : -0.15);
    PeopleFrame f = frameAt(0.05 * i, laser);
    f.people.push_back(seenWithOneLeg(1, leg, leg, laser));
    for (auto& due : tracks.push(f)) out.push_back(std::move(due));
  }
  for (auto& due : tracks.finish()) out.push_back(std::move(due));
  ASSERT_EQ(out.size(), 80u);
  // Wherever the window holds a whole cycle (10 scans, 0.5 s) on both sides.
  for (int i = 10; i < 70; ++i) {
    const TrackedPerson& p = out[size_t(i)].people.at(0);
    EXPECT_LT((p.position - centre(i)).norm(), 0.03) << "scan " << i;
    EXPECT_LT((p.position_laser - laser.inverse() * centre(i)).norm(), 0.03) << "scan " << i;
    EXPECT_NEAR(p.velocity.x(), 1.0, 0.1) << "scan " << i;
  }
  // At the very ends the window is one-sided (the first scans of a glimpse): fitted from the
  // strides after it, she is nearer her centre than the lone leg seen there (0.15 m off).
  for (const size_t i : {size_t(0), out.size() - 1}) {
    const double error = (out[i].people.at(0).position - centre(int(i))).norm();
    std::printf("scan %zu: %.3f m from her centre\n", i, error);
    EXPECT_LT(error, 0.10) << "scan " << i;  // measured 0.085 m
  }
}
