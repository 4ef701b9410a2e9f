#include <gtest/gtest.h>

#include "core/people/leg_detector.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

TEST(LegDetector, FindsOneLegInFrontOfAWall) {
  const auto scan = syntheticScan({{{2.0, 0.3}, 0.06}});
  const auto legs = LegDetector().detect(scan);
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_NEAR(legs[0].position.x(), 2.0, 0.03);
  EXPECT_NEAR(legs[0].position.y(), 0.3, 0.03);
  EXPECT_NEAR(legs[0].width, 0.12, 0.03);
  EXPECT_FALSE(legs[0].both_legs);
}

TEST(LegDetector, TwoLegsSideBySideAreTwoCandidates) {
  const auto scan = syntheticScan({{{2.0, 0.12}, 0.06}, {{2.0, -0.12}, 0.06}});
  const auto legs = LegDetector().detect(scan);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NEAR(legs[0].position.y(), -0.12, 0.03);  // beams run clockwise to counter-clockwise
  EXPECT_NEAR(legs[1].position.y(), 0.12, 0.03);
}

TEST(LegDetector, LegWidthsAcrossTheRangeBand) {
  // 0.10 and 0.14 m legs are found from 0.5 m out to 6 m (where they span only 2–3 beams).
  for (double r : {0.5, 1.0, 2.0, 4.0, 6.0}) {
    for (double diameter : {0.10, 0.14}) {
      const auto legs = LegDetector().detect(syntheticScan({{{r, 0.0}, diameter / 2}}, 7.0));
      ASSERT_EQ(legs.size(), 1u) << "range " << r << " diameter " << diameter;
      EXPECT_NEAR(legs[0].position.x(), r, 0.05) << r;
    }
  }
}

TEST(LegDetector, RejectsThinAndWideObjects) {
  // A 4 cm chair leg, a 3 cm easel leg, a 45 cm pillar, a 60 cm box-like disc.
  const auto scan = syntheticScan(
      {{{1.5, 0.5}, 0.02}, {{2.0, -0.5}, 0.015}, {{3.0, 1.2}, 0.225}, {{2.5, -1.5}, 0.3}});
  EXPECT_TRUE(LegDetector().detect(scan).empty());
}

TEST(LegDetector, ThresholdFollowsBetaRangeAndStep) {
  // τ = β·s·sin ϑ: two discs 0.25 m apart in depth are separate at 2 m with β = 3 (τ ≈ 5.2 cm
  // floored to 6 cm); a huge β merges them into one continuous, too wide interval.
  const auto scan = syntheticScan({{{2.0, 0.0}, 0.06}, {{2.25, 0.13}, 0.06}});
  EXPECT_EQ(LegDetector().detect(scan).size(), 1u);  // the rear one's left edge is occluded
  LegDetectorOptions loose;
  loose.beta = 40.0;
  loose.max_both_legs_width = 0.0;
  EXPECT_TRUE(LegDetector(loose).detect(scan).empty());
}

TEST(LegDetector, WallEdgesAndDoorFramesAreNoLegs) {
  // A wall with a 1 m door gap seen from the front: the frames are edges with a jump on one side
  // only.
  sensors::LaserScan s = syntheticScan({}, 3.0);
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double y = 3.0 * std::tan(s.angle(i));
    if (y > -0.5 && y < 0.5) s.ranges[i] = float(6.0 / std::cos(s.angle(i)));
  }
  EXPECT_TRUE(LegDetector().detect(s).empty());
}
