// People are born only where their legs get enough beams to be told from chair legs.
#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

/// Confirmed people after a leg pair (Ø 12 cm, 0.24 m apart) walks across at 0.8 m/s, x m ahead
/// of the laser, in front of a wall 12 m away.
size_t confirmedAfterWalkingAcross(double x, PeopleTrackerOptions options = {}) {
  PeopleTracker tracker(options);
  double y = -0.8;
  for (double t = 0.0; t < 2.0; t += 0.1, y += 0.08)
    tracker.update(syntheticScan({{{x, y - 0.12}, 0.06}, {{x, y + 0.12}, 0.06}}, 12.0, t), {});
  size_t n = 0;
  for (const auto& p : tracker.frame().people) n += p.id > 0;
  return n;
}

}  // namespace

TEST(BirthRange, AWalkerWithinTheBirthRangeIsConfirmed) {
  EXPECT_EQ(confirmedAfterWalkingAcross(4.0), 1u);
  EXPECT_EQ(confirmedAfterWalkingAcross(5.8), 1u);
}

TEST(BirthRange, AWalkerFartherAwayIsNotBornThere) {
  EXPECT_EQ(confirmedAfterWalkingAcross(7.0), 0u);
  // The detector does see her there: with the birth range at the detector's 8 m she is born.
  PeopleTrackerOptions far;
  far.max_birth_range = 8.0;
  EXPECT_EQ(confirmedAfterWalkingAcross(7.0, far), 1u);
}
