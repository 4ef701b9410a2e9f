#include "core/sim/giving_way.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace cicerone::sim;

namespace {

bool openFloor(const Eigen::Vector2d&, const Eigen::Vector2d&, double) { return true; }

/// Walkable where room(p) (the free distance at p) leaves r all along the way.
template <typename Room>
Walkable walkableWhere(Room room) {
  return [room](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r) {
    for (int i = 0; i <= 20; ++i) {
      if (room(a + (b - a) * (i / 20.0)) < r) return false;
    }
    return true;
  };
}

/// Distance from p to the line through a along direction u.
double offLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& u) {
  const Eigen::Vector2d d = p - a;
  return std::abs(u.x() * d.y() - u.y() * d.x()) / u.norm();
}

}  // namespace

TEST(GivingWay, SomeoneComingHeadOnIsPassedBeside) {
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{2.5, 0.1}, {-0.8, 0.0}, 0.2};
  const GivingWay g = giveWay(me, 0.0, {her}, openFloor);
  ASSERT_EQ(g.kind, GivingWay::Kind::StepAside);
  ASSERT_EQ(g.via.size(), 2u);
  // Away from her side (she is 0.1 m to my left): to the right, a body and a gap off her line.
  for (const Eigen::Vector2d& p : g.via) {
    EXPECT_LT(p.y(), 0.0);
    EXPECT_GE(offLine(p, her.position, her.velocity), 0.2 + 0.2 + 0.3);
  }
  // Past where she is now, going my way.
  EXPECT_GT(g.via[1].x(), her.position.x());
  EXPECT_GT(g.via[1].x(), g.via[0].x());
}

TEST(GivingWay, AWallOnTheNearSideSendsItToTheOtherSide) {
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{2.5, 0.1}, {-0.8, 0.0}, 0.2};
  // A wall along y = -0.5: the right-hand side has no room for a body.
  const auto room = [](const Eigen::Vector2d& p) { return p.y() + 0.5; };
  const GivingWay g = giveWay(me, 0.0, {her}, walkableWhere(room));
  ASSERT_EQ(g.kind, GivingWay::Kind::StepAside);
  for (const Eigen::Vector2d& p : g.via) EXPECT_GT(p.y(), her.position.y() + 0.7);
}

TEST(GivingWay, NoRoomOnEitherSideMeansWaiting) {
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{2.0, 0.0}, {-0.8, 0.0}, 0.2};
  const auto corridor = [](const Eigen::Vector2d& p) { return 0.45 - std::abs(p.y()); };
  EXPECT_EQ(giveWay(me, 0.0, {her}, walkableWhere(corridor)).kind, GivingWay::Kind::Wait);
}

TEST(GivingWay, SomeoneCrossingAheadIsWaitedFor) {
  // She crosses my way from the right, 1.2 m ahead: we would meet there in about 1.5 s.
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{1.2, -1.2}, {0.0, 0.8}, 0.2};
  EXPECT_EQ(giveWay(me, 0.0, {her}, openFloor).kind, GivingWay::Kind::Wait);
}

TEST(GivingWay, SomeoneStandingInTheWayIsWalkedRound) {
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{1.5, 0.0}, {0.0, 0.0}, 0.2};
  const GivingWay g = giveWay(me, 0.0, {her}, openFloor);
  ASSERT_EQ(g.kind, GivingWay::Kind::StepAside);
  for (const Eigen::Vector2d& p : g.via) EXPECT_GE(std::abs(p.y()), 0.7);
  EXPECT_GT(g.via[1].x(), her.position.x());
}

TEST(GivingWay, PeopleWhoPassWideOrWalkAwayAreLeftAlone) {
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  // Coming the other way 1.2 m to the side: we pass at 1.2 m.
  EXPECT_EQ(giveWay(me, 0.0, {{{3.0, 1.2}, {-0.8, 0.0}, 0.2}}, openFloor).kind,
            GivingWay::Kind::None);
  // Behind me, walking away.
  EXPECT_EQ(giveWay(me, 0.0, {{{-1.0, 0.0}, {-0.8, 0.0}, 0.2}}, openFloor).kind,
            GivingWay::Kind::None);
  // Ahead, walking away faster than I walk.
  EXPECT_EQ(giveWay(me, 0.0, {{{1.0, 0.0}, {1.0, 0.0}, 0.2}}, openFloor).kind,
            GivingWay::Kind::None);
  // Far away.
  EXPECT_EQ(giveWay(me, 0.0, {{{8.0, 0.0}, {-0.8, 0.0}, 0.2}}, openFloor).kind,
            GivingWay::Kind::None);
}

TEST(GivingWay, NeverStepsThroughAWall) {
  // Walking along a wall's end: the free side of her is beyond the wall, which is wide enough
  // there but is reached only through the wall (y = 0.6 for x < 3).
  const WalkerState me{{0.0, 0.0}, {0.8, 0.0}, 0.2};
  const WalkerState her{{2.0, 0.0}, {0.0, 0.0}, 0.2};
  const auto crosses_wall = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double) {
    return !((a.y() - 0.6) * (b.y() - 0.6) < 0.0 && std::min(a.x(), b.x()) < 3.0);
  };
  const auto no_room_below = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r) {
    return crosses_wall(a, b, r) && std::min(a.y(), b.y()) > -0.3;
  };
  EXPECT_EQ(giveWay(me, 0.0, {her}, no_room_below).kind, GivingWay::Kind::Wait);
}

TEST(GivingWay, BackingOffInACornerGoesWhereThereIsRoom) {
  // Me in a corner (walls x = 0 and y = 6.5), her standing north-east of me: straight away from
  // her is into the corner, so the step goes along the wall instead.
  const WalkerState me{{0.33, 7.27}, {0.0, 0.0}, 0.2};
  const Eigen::Vector2d her(0.6, 7.64);
  const auto room = [](const Eigen::Vector2d& p) { return std::min(p.x(), p.y() - 6.5); };
  const auto via = backOff(me, her, 0.7, walkableWhere(room));
  ASSERT_EQ(via.size(), 1u);
  EXPECT_GE(room(via[0]), 0.32);
  EXPECT_GT((via[0] - her).norm(), (me.position - her).norm());
  // Boxed in on every side: no step.
  const auto box = [](const Eigen::Vector2d& p) { return 0.35 - (p - Eigen::Vector2d(0.33, 7.27)).norm(); };
  EXPECT_TRUE(backOff(me, her, 0.7, walkableWhere(box)).empty());
}

TEST(GivingWay, WalkingOnIntoSomeoneIsSeenAhead) {
  const WalkerState me{{0.0, 0.0}, {0.6, 0.0}, 0.2};
  const Eigen::Vector2d east(1.0, 0.0);
  // Standing 0.6 m ahead, 0.1 m off my line: at 0.6 m/s we touch within 0.6 s.
  const WalkerState standing{{0.6, 0.1}, {0.0, 0.0}, 0.2};
  // (Someone behind me is no one I walk into.)
  const std::vector<WalkerState> others{{{-2.0, 0.0}, {0.0, 0.0}, 0.2}, standing};
  EXPECT_EQ(walksInto(me, east, 0.6, others, 0.6, 0.05), &others[1]);
  // Beside my way (we pass 0.5 m apart, centre to centre), too far ahead for the horizon, or
  // walking away faster than I walk: nobody.
  EXPECT_EQ(walksInto(me, east, 0.6, {{{0.6, 0.5}, {0.0, 0.0}, 0.2}}, 0.6, 0.05), nullptr);
  EXPECT_EQ(walksInto(me, east, 0.6, {{{1.5, 0.0}, {0.0, 0.0}, 0.2}}, 0.6, 0.05), nullptr);
  EXPECT_EQ(walksInto(me, east, 0.6, {{{0.5, 0.0}, {1.0, 0.0}, 0.2}}, 0.6, 0.05), nullptr);
  // Someone crossing into my way from the side, at my pace.
  EXPECT_NE(walksInto(me, east, 0.6, {{{0.3, -0.5}, {0.0, 0.8}, 0.2}}, 0.6, 0.05), nullptr);
}
