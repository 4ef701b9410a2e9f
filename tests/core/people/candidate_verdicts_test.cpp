// The tracker's verdicts on each leg candidate, which FOLLOW's safety rules read: a confirmed
// person's legs, clutter (a chair that has stood there), or neither (someone not confirmed).
#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

TEST(CandidateVerdicts, ChairLegsAreClutterAWalkersLegsArePersonANewcomerIsNeither) {
  PeopleTracker tracker;
  const std::vector<Disc> chair = {{{2.0, 1.5}, 0.05}, {{2.0, 1.9}, 0.05}};  // leg-shaped
  auto nearest = [](const PeopleFrame& f, Eigen::Vector2d p) -> const LegCandidate* {
    const LegCandidate* best = nullptr;
    for (const auto& c : f.candidates)
      if ((c.position - p).norm() < 0.15 && (!best || (c.position - p).norm() < (best->position - p).norm())) best = &c;
    return best;
  };
  int walker_seen_as_person = 0, walker_scans = 0, chair_scans = 0, newcomer_scans = 0;
  for (double t = 0.0; t <= 4.0 + 1e-9; t += 0.1) {
    // She walks across 3 m ahead at 0.8 m/s (legs 0.24 m apart); from t = 3 s a newcomer
    // appears 1.5 m ahead, still.
    const double y = -1.5 + 0.8 * t;
    std::vector<Disc> discs = chair;
    discs.push_back({{3.0, y - 0.12}, 0.06});
    discs.push_back({{3.0, y + 0.12}, 0.06});
    if (t >= 3.0) {
      discs.push_back({{1.5, -0.6}, 0.06});
      discs.push_back({{1.5, -0.36}, 0.06});
    }
    const PeopleFrame& f = tracker.update(syntheticScan(discs, 12.0, t), {});
    if (t >= 2.0) {
      for (const Eigen::Vector2d leg : {Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(2.0, 1.9)})
        if (const LegCandidate* c = nearest(f, leg)) {
          ++chair_scans;
          EXPECT_TRUE(c->clutter) << "t " << t;
          EXPECT_FALSE(c->person) << "t " << t;
        }
      if (const LegCandidate* c = nearest(f, {2.94, y - 0.12})) {
        ++walker_scans;
        walker_seen_as_person += c->person;
        EXPECT_FALSE(c->clutter) << "t " << t;
      }
    }
    if (t >= 3.0 && t < 3.5)
      if (const LegCandidate* c = nearest(f, {1.44, -0.6})) {
        ++newcomer_scans;
        EXPECT_FALSE(c->person) << "t " << t;
        EXPECT_FALSE(c->clutter) << "t " << t << ": a newcomer is not clutter at once";
      }
  }
  ASSERT_GT(walker_scans, 10);
  EXPECT_GT(chair_scans, 20);
  EXPECT_GE(newcomer_scans, 4);
  EXPECT_GE(walker_seen_as_person, walker_scans - 1);
}
