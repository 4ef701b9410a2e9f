// The look-around at a U-node: a full turn in place with 8 stops 45° apart, an image and a scan
// at each, driven only by odometry and source time.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"
#include "core/topology/look_around.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

// A base that turns exactly as told, with a camera and a laser at 10 Hz.
struct TurningBase {
  geometry::Pose2 pose{2.0, 1.0, 0.3};
  double t = 0.0;
  bool camera = true;
  bool stuck = false;

  void run(LookAround& look, double seconds, double* max_rate = nullptr) {
    const double dt = 0.01;
    for (double end = t + seconds; t < end && look.active(); t += dt) {
      if (std::fmod(t + 1e-9, 0.1) < dt) {
        auto scan = std::make_shared<sensors::LaserScan>();
        scan->timestamp = t;
        look.onScan(scan);
        if (camera) {
          auto image = std::make_shared<sensors::CameraFrame>();
          image->timestamp = t;
          look.onImage(image);
        }
      }
      const auto cmd = look.update(t, pose);
      EXPECT_EQ(cmd.linear, 0.0) << "a look-around never drives";
      if (max_rate) *max_rate = std::max(*max_rate, std::abs(cmd.angular));
      if (!stuck) pose = pose * geometry::Pose2(0.0, 0.0, cmd.angular * dt);
    }
  }
};

}  // namespace

TEST(LookAround, EightViewsEvery45DegreesOverAFullTurn) {
  LookAround look;
  TurningBase base;
  look.start(7, base.t, base.pose);
  double max_rate = 0.0;
  base.run(look, 60.0, &max_rate);
  EXPECT_FALSE(look.active());
  auto done = look.takeFinished();
  ASSERT_TRUE(done);
  EXPECT_EQ(done->first, 7);
  const NodeViews& v = done->second;
  EXPECT_TRUE(v.complete);
  ASSERT_EQ(v.views.size(), 8u);
  EXPECT_EQ(v.images(), 8);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(v.views[k].heading, k * M_PI / 4, 1e-12);
    // Where the base really stood at the stop: within 2° of the stop's heading.
    EXPECT_NEAR(geometry::angleDiff(v.views[k].T_start_base.theta(), k * M_PI / 4), 0.0, 0.035) << k;
    EXPECT_NEAR(v.views[k].T_start_base.translation().norm(), 0.0, 1e-9);
    ASSERT_TRUE(v.views[k].scan);
    // The image was taken after the base had settled at the stop, not while it turned.
    if (k > 0) { EXPECT_GT(v.views[k].image->timestamp, v.views[k - 1].image->timestamp + 0.5); }
  }
  EXPECT_LE(max_rate, LookAroundOptions{}.turn_rate + 1e-12);
  EXPECT_FALSE(look.takeFinished()) << "taken once";
  // A full turn and a little: about 2π / 0.5 rad/s plus the stops.
  EXPECT_GT(base.t, 2 * M_PI / 0.5);
  EXPECT_LT(base.t, 2 * M_PI / 0.5 + 8 * 1.5);
}

TEST(LookAround, WithoutACameraTheStopsAreMadeWithTheScanAlone) {
  LookAround look;
  TurningBase base;
  base.camera = false;
  look.start(3, base.t, base.pose);
  base.run(look, 60.0);
  auto done = look.takeFinished();
  ASSERT_TRUE(done);
  EXPECT_TRUE(done->second.complete);
  EXPECT_EQ(done->second.views.size(), 8u);
  EXPECT_EQ(done->second.images(), 0);
}

TEST(LookAround, AHeldBaseEndsItAndAnAbortKeepsTheViewsTaken) {
  LookAround look;
  TurningBase base;
  look.start(1, base.t, base.pose);
  base.run(look, 5.0);  // the first stops
  base.stuck = true;    // something holds it: it gives up rather than push for ever
  base.run(look, 20.0);
  auto done = look.takeFinished();
  ASSERT_TRUE(done);
  EXPECT_FALSE(done->second.complete);
  EXPECT_GE(done->second.views.size(), 2u);
  EXPECT_LT(done->second.views.size(), 8u);

  // Driven away by something else (a log replayed through the engine): it gives up at once.
  LookAround driven;
  driven.start(4, 0.0, {});
  driven.update(0.1, geometry::Pose2(0.05, 0.0, 0.0));
  EXPECT_TRUE(driven.active());
  driven.update(0.2, geometry::Pose2(0.15, 0.0, 0.0));
  EXPECT_FALSE(driven.active());

  LookAround again;
  again.start(2, 0.0, {});
  again.abort();
  ASSERT_TRUE(again.takeFinished());
  EXPECT_FALSE(again.active());
}
