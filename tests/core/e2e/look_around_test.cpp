// The look-around through the whole engine on the simulated robot: asked for a node, the robot
// turns in place through a full turn, and the node gets 8 images, one every 45° of its true
// heading, taken standing still.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <optional>

#include "core/geometry/angle.h"
#include "core/pipeline/engine.h"
#include "core/sim/simulator.h"

using namespace cicerone;

TEST(LookAroundE2e, TheRobotTurnsOnceInPlaceAndTheNodeGetsEightViews) {
  auto world = sim::loadWorld(CICERONE_SOURCE_DIR "/resources/worlds/museum.json");
  ASSERT_TRUE(world) << world.error().message;
  sim::SimulatorOptions options;
  options.seed = 2;
  options.visitors = false;
  options.camera.rate_hz = 2.0;
  sim::Simulator simulator(*world, options);
  pipeline::EngineOptions engine_options;
  engine_options.slam_enabled = true;
  engine_options.mapping_overflow = pipeline::OverflowPolicy::Block;
  pipeline::Engine engine(engine_options);
  std::mutex mutex;
  std::optional<sensors::VelocityCommand> command;
  double max_linear = 0.0, max_angular = 0.0;
  engine.setCommandListener([&](const sensors::VelocityCommand& c) {
    std::lock_guard lock(mutex);
    command = c;
    max_linear = std::max(max_linear, std::abs(c.linear));
    max_angular = std::max(max_angular, std::abs(c.angular));
  });
  engine.start();
  const geometry::Pose2 start = simulator.groundTruth().robot;
  std::vector<sensors::Message> out;
  bool asked = false;
  double turned = 0.0, last_theta = start.theta(), max_offset = 0.0;
  std::vector<std::pair<double, double>> truth_heading;  // (time, true heading turned)
  while (simulator.time() < 40.0) {
    {
      std::lock_guard lock(mutex);
      if (command) simulator.setCommand(*command);
      command.reset();
    }
    out.clear();
    simulator.step(out);
    for (auto& m : out) engine.push(std::move(m));
    if (!out.empty()) engine.flush();
    const auto truth = simulator.groundTruth();
    turned += geometry::angleDiff(truth.robot.theta(), last_theta);
    last_theta = truth.robot.theta();
    max_offset = std::max(max_offset, truth.robot.distanceTo(start));
    truth_heading.emplace_back(simulator.time(), turned);
    if (!asked && simulator.time() > 1.0) {
      pipeline::GuidanceWorker::Command there;
      there.label = "Entrance";
      engine.requestNode(there);
      asked = true;
    }
  }
  engine.stop();
  const auto map = engine.topology();
  ASSERT_TRUE(map);
  ASSERT_EQ(map->nodes().size(), 1u);
  const auto& views = map->nodes().front().views;
  ASSERT_TRUE(views) << "no look-around";
  EXPECT_TRUE(views->complete);
  ASSERT_EQ(views->views.size(), 8u);
  EXPECT_EQ(views->images(), 8);
  // One full turn in place: about 360°, no wandering, never driving.
  EXPECT_NEAR(turned, 7 * M_PI / 4, 0.1);  // it ends at the last stop, 315°
  EXPECT_LT(max_offset, 0.05);
  EXPECT_EQ(max_linear, 0.0);
  EXPECT_LE(max_angular, engine_options.limits.max_angular + 1e-9);
  // Each image shows the robot's true heading at its stop, 45° after the one before.
  auto headingAt = [&](double t) {
    for (const auto& [time, h] : truth_heading)
      if (time >= t) return h;
    return truth_heading.back().second;
  };
  for (int k = 0; k < 8; ++k) {
    const auto& v = views->views[size_t(k)];
    ASSERT_TRUE(v.image);
    EXPECT_NEAR(headingAt(v.image->timestamp), k * M_PI / 4, geometry::degToRad(4.0)) << "view " << k;
    EXPECT_NEAR(geometry::angleDiff(v.T_start_base.theta(), k * M_PI / 4), 0.0, geometry::degToRad(4.0));
  }
}
