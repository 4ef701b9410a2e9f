// A visitor stood where the curator now stands (a painting both look at): the clutter map took
// his still legs for clutter, and her leg in the same place was nobody's, so her track sat on
// her other leg, 0.12 m off (the guided tour's seed 2, session 17: a U-node 0.122 m off).
#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

// She walks along +y, 3 m ahead, at 0.8 m/s and stops at (3, 0.2) facing the laser, her feet
// at y 0.08 and 0.32, side by side across the beam; a still leg-shaped thing (the visitor's
// leg) stands at (3.05, 0.46), 0.15 m from her left foot, until 3.2 s.
double errorWhileSheStands(double standing_stance) {
  PeopleTrackerOptions options;
  options.standing_stance = standing_stance;
  PeopleTracker tracker(options);
  double error = 0.0;
  int n = 0;
  for (double t = 0.0; t <= 6.0 + 1e-9; t += 0.1) {
    const double y = std::min(-2.0 + 0.8 * t, 0.2);
    const bool walking = -2.0 + 0.8 * t < 0.2;
    const double stride = walking ? 0.2 * std::sin(2.0 * M_PI * t) : 0.0;
    std::vector<Disc> discs = walking
        ? std::vector<Disc>{{{2.94, y + stride}, 0.06}, {{3.06, y - stride}, 0.06}}
        : std::vector<Disc>{{{3.0, 0.32}, 0.06}, {{3.0, 0.08}, 0.06}};
    if (t < 3.2) discs.push_back({{3.05, 0.46}, 0.05});
    const PeopleFrame& f = tracker.update(syntheticScan(discs, 12.0, t), {});
    if (t >= 4.0)
      for (const auto& p : f.people)
        if (p.seen && (p.position_laser - Eigen::Vector2d(3.0, 0.2)).norm() < 0.4) {
          error += (p.position_laser - Eigen::Vector2d(3.0, 0.2)).norm();
          ++n;
        }
  }
  return n >= 15 ? error / n : 1e9;
}

}  // namespace

TEST(StandingBesideClutter, SheTakesHerOtherLegBackFromTheClutterMap) {
  const double without = errorWhileSheStands(0.0), with = errorWhileSheStands(0.35);
  std::printf("standing beside clutter: mean error %.3f m without, %.3f m with\n", without, with);
  EXPECT_GT(without, 0.09);
  EXPECT_LT(with, 0.04);
}
