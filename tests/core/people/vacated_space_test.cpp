#include <gtest/gtest.h>

#include "core/people/vacated_space.h"
#include "people_test_util.h"

using namespace cicerone::people;
using namespace cicerone::people::testing;

TEST(VacatedSpace, APlaceStillHeldIsOccupied) {
  // A table leg (5 cm) still standing where a candidate was.
  const auto scan = syntheticScan({{{2.0, 0.3}, 0.025}});
  EXPECT_EQ(placeEvidence(scan, {2.0, 0.3}, {}), PlaceEvidence::Occupied);
}

TEST(VacatedSpace, APlaceSeenThroughIsVacated) {
  const auto scan = syntheticScan({{{2.0, 0.8}, 0.06}});  // she walked 0.5 m to the left
  EXPECT_EQ(placeEvidence(scan, {2.0, 0.3}, {}), PlaceEvidence::Vacated);
}

TEST(VacatedSpace, HiddenBySomethingElseIsNotVacated) {
  // A pillar in front of the old place: nobody can tell, so no evidence of motion.
  const auto scan = syntheticScan({{{1.0, 0.15}, 0.1}});
  EXPECT_EQ(placeEvidence(scan, {2.0, 0.3}, {}), PlaceEvidence::Occupied);
}

TEST(VacatedSpace, HiddenByHerOwnLegCountsAsVacated) {
  // Walking towards the laser: her old place is behind her leg now.
  const Eigen::Vector2d leg(1.6, 0.24);
  const auto scan = syntheticScan({{leg, 0.06}});
  const Eigen::Vector2d own[] = {leg};
  EXPECT_EQ(placeEvidence(scan, {2.0, 0.3}, own), PlaceEvidence::Vacated);
}

TEST(VacatedSpace, OutsideTheViewIsUnknown) {
  const auto scan = syntheticScan({});
  EXPECT_EQ(placeEvidence(scan, {-1.0, 0.2}, {}), PlaceEvidence::Unknown);
}
