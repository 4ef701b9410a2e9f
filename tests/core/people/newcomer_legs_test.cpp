// A newcomer (a walker not yet confirmed) claims the legs nearest him, but a person has only
// two: a leg of hers beyond his two nearest is hers, even when it is nearer his centre than hers.
#include <gtest/gtest.h>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

constexpr double kLeg = 0.06;  // leg radius

bool hasLegNear(const PeopleFrame& f, int id, const Eigen::Vector2d& leg, double within) {
  for (const auto& p : f.people)
    if (p.id == id)
      for (int l = 0; l < p.leg_count; ++l)
        if ((p.legs_laser[size_t(l)] - leg).norm() < within) return true;
  return false;
}

}  // namespace

// Room E in the museum, seed 4 (docs/people.md, "Session 20"): she stands with one foot hidden
// behind the other, and steps it out towards a visitor walking past just behind her, who
// appeared a moment ago and is not yet confirmed. Her foot is 0.43 m from her other foot and
// 0.30 m from his centre; his own feet are 0.20 m from it. With every leg nearer him than her
// withheld from her, her stepping foot went unowned for 6 scans and her track measured one leg.
TEST(NewcomerLegs, HerSteppingFootIsHersWhenAVisitorJustBehindHasTwoLegsOfHisOwn) {
  PeopleTracker tracker;
  const Eigen::Vector2d near_foot(1.75, 0.35), hidden_foot(2.15, 0.43), stepped_foot(2.0, 0.0);
  constexpr double kStep = 3.2, kAppears = 2.9;
  int her = 0, unowned = 0, checked = 0;
  for (double t = 0.0; t <= 4.5 + 1e-9; t += 0.1) {
    // She walks +y at 0.6 m/s to be confirmed, then stands with her far foot hidden behind the
    // near one (same bearing), and at kStep steps it out to (2.0, 0).
    std::vector<Disc> discs;
    if (t < 2.5 - 1e-9) {
      const double y = -1.15 + 0.6 * t;
      discs = {{{1.75, y - 0.12}, kLeg}, {{1.75, y + 0.12}, kLeg}};
    } else {
      discs = {{near_foot, kLeg}, {t < kStep - 1e-9 ? hidden_foot : stepped_foot, kLeg}};
    }
    // He steps out (from behind a door frame, say) at kAppears, 0.95 m from her, and walks +y
    // at 1 m/s along x = 2.3, mid-stride (feet 0.4 m apart), level with her foot at kStep.
    const Eigen::Vector2d him(2.3, -0.3 + 1.0 * (t - kAppears));
    if (t >= kAppears - 1e-9) {
      discs.push_back({him - Eigen::Vector2d(0, 0.2), kLeg});
      discs.push_back({him + Eigen::Vector2d(0, 0.2), kLeg});
    }
    const PeopleFrame& f = tracker.update(syntheticScan(discs, 6.0, t), {});
    if (std::abs(t - 2.8) < 1e-6) {
      for (const auto& p : f.people)
        if ((p.position_laser - near_foot).norm() < 0.3) her = p.id;
      ASSERT_GT(her, 0) << "she is confirmed before she steps";
    }
    if (std::abs(t - kStep) < 1e-6) {
      // The scene is what it claims: her foot nearer his centre than her other foot, and he
      // not yet a person.
      ASSERT_LT((stepped_foot - him).norm(), (stepped_foot - near_foot).norm());
      for (const auto& p : f.people) ASSERT_GT((p.position_laser - him).norm(), 0.3) << "he is confirmed already";
    }
    if (t < kStep - 1e-9 || t > 3.7 + 1e-9) continue;
    ++checked;
    if (!hasLegNear(f, her, stepped_foot, 0.1)) ++unowned;
    const auto hers = std::find_if(f.people.begin(), f.people.end(), [&](const auto& p) { return p.id == her; });
    ASSERT_NE(hers, f.people.end()) << "t " << t << ": her identity is gone";
    EXPECT_LT((hers->position_laser - 0.5 * (near_foot + stepped_foot)).norm(), 0.1) << "t " << t;
  }
  EXPECT_EQ(checked, 6);
  EXPECT_EQ(unowned, 0) << "scans in which her stepping foot was not hers";
}
