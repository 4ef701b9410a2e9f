#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

/// Her two legs (Ø 12 cm, 0.24 m apart) with her centre at (x, y), laser frame.
std::vector<Disc> legsAt(double x, double y) {
  return {{{x, y - 0.12}, 0.06}, {{x, y + 0.12}, 0.06}};
}

int idNear(const PeopleFrame& f, double x, double y) {
  for (const auto& p : f.people)
    if (p.seen && (p.position_laser - Eigen::Vector2d(x, y)).norm() < 0.3) return p.id;
  return 0;
}

}  // namespace

TEST(Reidentification, SheKeepsHerIdentityAfterALongOcclusionAndNeedNotWalkFirst) {
  PeopleTracker tracker;
  double t = 0.0;
  double y = -0.6;
  // She walks across at 0.8 m/s, 2.5 m ahead, and is confirmed.
  for (; t < 1.5; t += 0.1, y += 0.08) tracker.update(syntheticScan(legsAt(2.5, y), 5.0, t), {});
  const int id = idNear(tracker.frame(), 2.5, y - 0.08);
  ASSERT_GT(id, 0);
  // Gone for 3 s (behind a door frame: twice the occlusion timeout).
  for (; t < 4.5; t += 0.1) tracker.update(syntheticScan({}, 5.0, t), {});
  EXPECT_TRUE(tracker.frame().people.empty());
  // Back, standing still, a little farther on: the same identity within a few scans.
  int again = 0;
  for (int k = 0; k < 6 && !again; ++k, t += 0.1)
    again = idNear(tracker.update(syntheticScan(legsAt(2.5, y + 0.3), 5.0, t), {}), 2.5, y + 0.3);
  EXPECT_EQ(again, id);
}

TEST(Reidentification, SomeoneFarFromWhereSheVanishedIsNotHer) {
  PeopleTracker tracker;
  double t = 0.0;
  double y = -0.6;
  for (; t < 1.5; t += 0.1, y += 0.08) tracker.update(syntheticScan(legsAt(2.5, y), 5.0, t), {});
  ASSERT_GT(idNear(tracker.frame(), 2.5, y - 0.08), 0);
  for (; t < 4.5; t += 0.1) tracker.update(syntheticScan({}, 5.0, t), {});
  // Someone standing 2 m away from her last place is not confirmed at all (no motion), and
  // certainly not as her.
  for (int k = 0; k < 10; ++k, t += 0.1) tracker.update(syntheticScan(legsAt(1.5, -1.5), 5.0, t), {});
  EXPECT_EQ(idNear(tracker.frame(), 1.5, -1.5), 0);
}

TEST(Reidentification, AHeldIdentityOutlastsTheReidentificationTime) {
  // The robot looks around at a node: she is out of view for longer than reid_time (10 s).
  for (const bool held : {false, true}) {
    PeopleTracker tracker;
    double t = 0.0;
    double y = -0.6;
    for (; t < 1.5; t += 0.1, y += 0.08) tracker.update(syntheticScan(legsAt(2.5, y), 5.0, t), {});
    const int id = idNear(tracker.frame(), 2.5, y - 0.08);
    ASSERT_GT(id, 0);
    if (held) tracker.holdIdentity(id);
    for (; t < 14.0; t += 0.1) tracker.update(syntheticScan({}, 5.0, t), {});
    int again = 0;
    for (int k = 0; k < 6 && !again; ++k, t += 0.1)
      again = idNear(tracker.update(syntheticScan(legsAt(2.5, y), 5.0, t), {}), 2.5, y);
    if (held)
      EXPECT_EQ(again, id);
    else
      EXPECT_NE(again, id) << "without the hold she is forgotten after reid_time";
  }
}
