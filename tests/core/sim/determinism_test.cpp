#include <gtest/gtest.h>

#include <cstring>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

struct Recording {
  std::vector<sensors::LaserScan> scans;
  std::vector<sensors::Odometry> odometry;
};

Recording record(std::uint64_t seed) {
  auto world = loadWorld(worldPath("museum.json"));
  EXPECT_TRUE(world.ok()) << world.error().message;
  SimulatorOptions o;
  o.seed = seed;
  o.camera.enabled = false;
  Simulator sim(std::move(world.value()), o);
  Recording r;
  for (int k = 0; k < 40; ++k) {
    sim.setCommand({0.0, 0.3 * ((k % 3) - 1) + 0.05, 0.4 * ((k % 5) - 2)});
    const auto msgs = runFor(sim, 0.25);
    for (const auto& s : messagesOf<sensors::LaserScan>(msgs)) r.scans.push_back(s);
    for (const auto& o2 : messagesOf<sensors::Odometry>(msgs)) r.odometry.push_back(o2);
  }
  return r;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(Determinism, SameSeedSameBitsDifferentSeedDiffers) {
  const Recording a = record(42), b = record(42), c = record(43);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  ASSERT_EQ(a.odometry.size(), b.odometry.size());
  ASSERT_GT(a.scans.size(), 90u);
  for (size_t i = 0; i < a.scans.size(); ++i) {
    ASSERT_EQ(a.scans[i].ranges.size(), b.scans[i].ranges.size());
    EXPECT_EQ(0, std::memcmp(a.scans[i].ranges.data(), b.scans[i].ranges.data(),
                             a.scans[i].ranges.size() * sizeof(float)))
        << "scan " << i;
    EXPECT_TRUE(sameBits(a.scans[i].timestamp, b.scans[i].timestamp));
  }
  for (size_t i = 0; i < a.odometry.size(); ++i) {
    EXPECT_TRUE(sameBits(a.odometry[i].pose.x(), b.odometry[i].pose.x()));
    EXPECT_TRUE(sameBits(a.odometry[i].pose.y(), b.odometry[i].pose.y()));
    EXPECT_TRUE(sameBits(a.odometry[i].pose.theta(), b.odometry[i].pose.theta()));
  }
  ASSERT_EQ(a.scans.size(), c.scans.size());
  bool differs = false;
  for (size_t i = 0; i < a.scans.size() && !differs; ++i) {
    differs = std::memcmp(a.scans[i].ranges.data(), c.scans[i].ranges.data(),
                          a.scans[i].ranges.size() * sizeof(float)) != 0;
  }
  EXPECT_TRUE(differs);
  EXPECT_FALSE(sameBits(a.odometry.back().pose.x(), c.odometry.back().pose.x()));
}

TEST(Determinism, MessagesAreInTimestampOrder) {
  auto world = loadWorld(worldPath("museum.json"));
  ASSERT_TRUE(world.ok());
  SimulatorOptions o;
  o.camera.rate_hz = 2.0;
  Simulator sim(std::move(world.value()), o);
  sim.setCommand({0.0, 0.2, 0.1});
  const auto msgs = runFor(sim, 3.0);
  ASSERT_FALSE(msgs.empty());
  for (size_t i = 1; i < msgs.size(); ++i) {
    EXPECT_LE(sensors::timestampOf(msgs[i - 1]), sensors::timestampOf(msgs[i]));
  }
  EXPECT_EQ(messagesOf<sensors::Odometry>(msgs).size(), 150u);
  EXPECT_EQ(messagesOf<sensors::LaserScan>(msgs).size(), 30u);
  EXPECT_EQ(messagesOf<sensors::GroundTruth>(msgs).size(), 30u);
  EXPECT_EQ(messagesOf<sensors::Inclination>(msgs).size(), 30u);
  EXPECT_EQ(messagesOf<sensors::CameraFrame>(msgs).size(), 6u);
  for (const auto& inc : messagesOf<sensors::Inclination>(msgs)) {
    EXPECT_LT(std::abs(inc.roll), 0.005);
    EXPECT_LT(std::abs(inc.pitch), 0.005);
  }
}
