// A person walking away from the laser: at mid-stride her legs line up along the beam and the
// far one hides behind the near one, only a sliver of it showing. The lone-leg model puts her
// centre beyond the leg it sees, where it is, instead of at that leg.
#include <gtest/gtest.h>

#include <cmath>

#include "core/people/people_tracker.h"
#include "people_test_util.h"

using namespace cicerone;
using namespace cicerone::people;
using namespace cicerone::people::testing;

namespace {

struct Walk {
  double lone_leg_scans = 0;
  double lone_leg_signed_error = 0.0;  ///< m along x (the beam), track minus her centre
  double mean_abs_error = 0.0;         ///< m, every scan after confirmation
};

// She walks straight away along x at 0.8 m/s from 1.5 m, a gait cycle a second, feet 0.5 m
// apart at mid-stride and 0.12 m apart across (legs 0.06 m in radius).
Walk walkAway(bool lone_leg_model) {
  PeopleTrackerOptions options;
  options.lone_leg_model = lone_leg_model;
  PeopleTracker tracker(options);
  Walk w;
  int scans = 0;
  for (double t = 0.0; t <= 3.0 + 1e-9; t += 0.1) {
    const double x = 1.5 + 0.8 * t, stride = 0.25 * std::sin(2.0 * M_PI * t);
    const std::vector<Disc> legs = {{{x + stride, -0.06}, 0.06}, {{x - stride, 0.06}, 0.06}};
    const PeopleFrame& f = tracker.update(syntheticScan(legs, 12.0, t), {});
    for (const auto& p : f.people) {
      if (!p.seen) continue;
      const double along = p.position_laser.x() - x;
      w.mean_abs_error += (p.position_laser - Eigen::Vector2d(x, 0.0)).norm();
      ++scans;
      if (p.leg_count == 1) {
        w.lone_leg_signed_error += along;
        ++w.lone_leg_scans;
      }
    }
  }
  if (scans) w.mean_abs_error /= scans;
  if (w.lone_leg_scans) w.lone_leg_signed_error /= w.lone_leg_scans;
  return w;
}

}  // namespace

TEST(LoneLeg, HerCentreIsBeyondTheLegThatHidesTheOther) {
  const Walk plain = walkAway(false), model = walkAway(true);
  std::printf("plain: %g lone-leg scans, signed error there %.3f m, mean error %.3f m\n",
              plain.lone_leg_scans, plain.lone_leg_signed_error, plain.mean_abs_error);
  std::printf("model: %g lone-leg scans, signed error there %.3f m, mean error %.3f m\n",
              model.lone_leg_scans, model.lone_leg_signed_error, model.mean_abs_error);
  ASSERT_GE(plain.lone_leg_scans, 5);
  ASSERT_GE(model.lone_leg_scans, 5);
  // Without it the track is pulled towards the laser whenever one leg hides the other.
  EXPECT_LT(plain.lone_leg_signed_error, -0.05);
  EXPECT_GT(model.lone_leg_signed_error, plain.lone_leg_signed_error + 0.05);
  EXPECT_LT(std::abs(model.lone_leg_signed_error), std::abs(plain.lone_leg_signed_error));
  EXPECT_LT(model.mean_abs_error, plain.mean_abs_error);
}
