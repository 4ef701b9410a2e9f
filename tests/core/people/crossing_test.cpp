// A visitor walks in front of the followed person and hides her: her track must not take his
// legs, even before he is confirmed as a person himself.
#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

std::vector<Disc> legsAt(double x, double y) { return {{{x, y - 0.12}, 0.06}, {{x, y + 0.12}, 0.06}}; }

const TrackedPerson* nearest(const PeopleFrame& f, double x, double y, double within) {
  const TrackedPerson* best = nullptr;
  for (const auto& p : f.people)
    if (p.seen && (p.position_laser - Eigen::Vector2d(x, y)).norm() < within &&
        (!best || (p.position_laser - Eigen::Vector2d(x, y)).norm() < (best->position_laser - Eigen::Vector2d(x, y)).norm()))
      best = &p;
  return best;
}

}  // namespace

// She walks across 3 m ahead (+y, 0.8 m/s) and is confirmed; he steps out 2.6 m ahead, just
// before their paths cross, walking the other way, and hides her as he passes.
TEST(Crossing, AVisitorPassingInFrontDoesNotTakeHerIdentity) {
  PeopleTracker tracker;
  int her = 0;
  for (double t = 0.0; t <= 3.0 + 1e-9; t += 0.1) {
    const double y_her = -1.2 + 0.8 * t, y_him = 0.6 - 0.8 * (t - 1.3);
    std::vector<Disc> discs = legsAt(3.0, y_her);
    if (t >= 1.3) {
      const auto his = legsAt(2.6, y_him);
      discs.insert(discs.end(), his.begin(), his.end());
    }
    const PeopleFrame& f = tracker.update(syntheticScan(discs, 12.0, t), {});
    if (std::abs(t - 1.2) < 1e-6) {
      const TrackedPerson* p = nearest(f, 3.0, y_her, 0.3);
      ASSERT_TRUE(p && p->id > 0);
      her = p->id;
    }
    if (t > 1.3) {
      const TrackedPerson* him = nearest(f, 2.6, y_him, 0.25);
      if (him) EXPECT_NE(him->id, her) << "t " << t << ": her identity on his legs";
    }
  }
  const PeopleFrame& f = tracker.frame();
  const TrackedPerson* p = nearest(f, 3.0, -1.2 + 0.8 * 3.0, 0.4);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->id, her);
}
