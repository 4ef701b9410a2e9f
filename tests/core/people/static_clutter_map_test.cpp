#include <gtest/gtest.h>

#include "core/people/static_clutter_map.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

StaticClutterMap staticAt(const Eigen::Vector2d& p) {
  StaticClutterMap map;
  for (double t = 0.0; t <= 1.0; t += 0.1) map.observe(p, t);
  EXPECT_TRUE(map.isStatic(p, 1.0));
  return map;
}

}  // namespace

// The museum, seed 3 (session 12): a visitor stood at a painting long enough for his legs to
// be static clutter; the curator stood on the same spot a while later, and one of her legs was
// nobody's (static), so her node was put on the other one, 0.12 m off.
TEST(StaticClutterMap, APlaceSeenEmptyIsForgotten) {
  const Eigen::Vector2d place(2.0, 0.3);  // odom = laser frame
  StaticClutterMap map = staticAt(place);
  map.forgetSeenThrough(syntheticScan({}, 5.0, 1.1), {});  // the laser sees the wall behind it
  EXPECT_FALSE(map.isStatic(place, 1.1));
}

TEST(StaticClutterMap, AThinLegInItsCellIsNotSeenThrough) {
  // A chair leg (Ø 3 cm) off the middle of its cell: most beams across the cell pass it by,
  // one or two end on it. It stays clutter.
  const Eigen::Vector2d leg(2.04, 0.32);
  StaticClutterMap map = staticAt(leg);
  map.forgetSeenThrough(syntheticScan({{leg, 0.015}}, 5.0, 1.1), {});
  EXPECT_TRUE(map.isStatic(leg, 1.1));
  // Hidden behind something nearer, it is not seen at all: kept.
  map.forgetSeenThrough(syntheticScan({{{1.0, 0.15}, 0.2}}, 5.0, 1.2), {});
  EXPECT_TRUE(map.isStatic(leg, 1.2));
}
