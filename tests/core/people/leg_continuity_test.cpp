// A person's leg is the candidate nearest where that leg just was, not the one nearest her
// centre: a stride puts her foot a long way from her centre, and nearer to someone else's.
#include <gtest/gtest.h>

#include <cmath>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

constexpr double kLeg = 0.06;  // leg radius

const TrackedPerson* nearestPerson(const PeopleFrame& f, const Eigen::Vector2d& p, double within) {
  const TrackedPerson* best = nullptr;
  for (const auto& person : f.people)
    if (person.seen && (person.position_laser - p).norm() < within &&
        (!best || (person.position_laser - p).norm() < (best->position_laser - p).norm()))
      best = &person;
  return best;
}

/// Where a confirmed person's legs are this scan (those seen), by identity.
bool hasLegNear(const TrackedPerson& p, const Eigen::Vector2d& leg, double within) {
  for (int l = 0; l < p.leg_count; ++l)
    if ((p.legs_laser[size_t(l)] - leg).norm() < within) return true;
  return false;
}

/// The scenario of room E's crossing (docs/people.md, "Session 19"), with a pillar for the
/// occlusion: he walks towards her, passes behind a pillar and stops there, unseen, while his
/// track coasts on towards her; she then takes a long step towards him. Returns how many scans
/// his identity held her stepping foot.
int scansHisTrackHeldHerFoot(double leg_gate) {
  PeopleTrackerOptions options;
  options.leg_gate = leg_gate;
  PeopleTracker tracker(options);
  const Eigen::Vector2d pillar(1.5, -0.65);  // hides bearings -30..-16 degrees
  int her = 0, his = 0, held = 0;
  for (double t = 0.0; t <= 4.0 + 1e-9; t += 0.1) {
    std::vector<Disc> discs{{pillar, 0.2}};
    // Her: first she walks across (+y) at 0.6 m/s to be confirmed, then stands at (3.0, 0)
    // with her feet 0.24 m apart, and from 2.6 s steps her right foot 0.4 m towards him.
    const double y_her = std::min(-0.9 + 0.6 * t, 0.0);
    const double step = std::clamp((t - 2.6) / 0.3, 0.0, 1.0);
    const Eigen::Vector2d left(3.0, y_her + 0.12), right(3.0, y_her - 0.12 - 0.4 * step);
    discs.push_back({left, kLeg});
    discs.push_back({right, kLeg});
    // Him: walks +y at 0.8 m/s from y = -3.4 (legs fore and aft), behind the pillar from
    // y = -1.75 on, and stops at y = -1.4, still behind it.
    const double y_him = std::min(-3.4 + 0.8 * t, -1.4);
    discs.push_back({{2.9, y_him}, kLeg});
    discs.push_back({{3.1, y_him}, kLeg});
    const PeopleFrame& f = tracker.update(syntheticScan(discs, 6.0, t), {});
    if (std::abs(t - 1.9) < 1e-6) {
      const TrackedPerson* a = nearestPerson(f, {3.0, y_her}, 0.3);
      const TrackedPerson* b = nearestPerson(f, {3.0, y_him}, 0.3);
      EXPECT_TRUE(a && b) << "both confirmed before the pillar hides him";
      if (!a || !b) return -1;
      her = a->id, his = b->id;
    }
    if (t < 2.6 || !his) continue;
    for (const auto& p : f.people)
      if (p.id == his && hasLegNear(p, right, 0.1)) ++held;
    const TrackedPerson* a = nearestPerson(f, {3.0, y_her}, 0.35);
    EXPECT_TRUE(a && a->id == her) << "t " << t << ": her identity is not on her";
  }
  return held;
}

}  // namespace

TEST(LegContinuity, HerSteppingFootStaysHersWhenACoastingTrackIsNearer) {
  // Measured: with centre distance only, his coasting track holds her foot for 8 scans.
  const int without = scansHisTrackHeldHerFoot(0.0);
  EXPECT_GT(without, 0) << "the scenario no longer tests anything";
  EXPECT_EQ(scansHisTrackHeldHerFoot(PeopleTrackerOptions{}.leg_gate), 0);
}
