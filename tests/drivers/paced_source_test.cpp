#include <gtest/gtest.h>

#include <chrono>
#include <mutex>

#include "drivers/paced_source.h"

using namespace cicerone;
using namespace std::chrono_literals;

namespace {

/// Odometry every 10 ms of source time and a scan every 100 ms, `count` odometry messages.
class TickProducer : public drivers::MessageProducer {
 public:
  explicit TickProducer(int count) : count_(count) {}
  bool produce(std::vector<sensors::Message>& out) override {
    if (i_ >= count_) return false;
    sensors::Odometry o;
    o.timestamp = 100.0 + 0.01 * i_;
    o.linear_velocity = last_command_linear_;
    out.push_back(o);
    if (i_ % 10 == 9) {
      sensors::LaserScan s;
      s.timestamp = o.timestamp;
      out.push_back(s);
    }
    ++i_;
    return true;
  }
  void applyCommand(const sensors::VelocityCommand& c) override { last_command_linear_ = c.linear; }

 private:
  int count_;
  int i_ = 0;
  double last_command_linear_ = 0.0;
};

struct Collector {
  std::mutex m;
  std::vector<double> times;
  int scans = 0;
  double last_linear = 0.0;
  void operator()(sensors::Message&& msg) {
    std::lock_guard l(m);
    times.push_back(sensors::timestampOf(msg));
    if (std::holds_alternative<sensors::LaserScan>(msg)) ++scans;
    if (auto* o = std::get_if<sensors::Odometry>(&msg)) last_linear = o->linear_velocity;
  }
};

}  // namespace

TEST(PacedSource, AsFastAsPossibleDeliversEverythingInOrder) {
  drivers::PacedSource source("ticks", std::make_unique<TickProducer>(1000));
  source.setSpeed(0.0);
  Collector c;
  source.start([&](sensors::Message&& m) { c(std::move(m)); });
  source.waitUntilFinished();
  const auto st = source.status();
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(c.times.size(), 1100u);
  EXPECT_EQ(c.scans, 100);
  EXPECT_TRUE(std::is_sorted(c.times.begin(), c.times.end()));
  EXPECT_DOUBLE_EQ(st.start_time, 100.0);
  EXPECT_NEAR(st.source_time, 100.0 + 9.99, 1e-9);
}

TEST(PacedSource, RealTimePacingFollowsTimestamps) {
  // 0.3 s of data at 2x: must take about 0.15 s of wall time, never much less.
  drivers::PacedSource source("ticks", std::make_unique<TickProducer>(31));
  source.setSpeed(2.0);
  Collector c;
  const auto t0 = std::chrono::steady_clock::now();
  source.start([&](sensors::Message&& m) { c(std::move(m)); });
  source.waitUntilFinished();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.145);
  EXPECT_LT(wall, 1.0);  // generous: only guards against a pacing that never ends
  EXPECT_EQ(c.times.size(), 34u);
}

TEST(PacedSource, PauseHoldsAndStepReleasesOneScan) {
  drivers::PacedSource source("ticks", std::make_unique<TickProducer>(1000));
  source.setSpeed(0.0);
  source.setPaused(true);
  Collector c;
  source.start([&](sensors::Message&& m) { c(std::move(m)); });
  std::this_thread::sleep_for(50ms);
  {
    std::lock_guard l(c.m);
    EXPECT_EQ(c.times.size(), 0u);
  }
  source.stepOnce();
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(5ms);
    std::lock_guard l(c.m);
    if (c.scans == 1) break;
  }
  std::this_thread::sleep_for(30ms);
  {
    std::lock_guard l(c.m);
    EXPECT_EQ(c.scans, 1);
    EXPECT_EQ(c.times.size(), 11u);  // ten odometry messages and the scan
  }
  source.setPaused(false);
  source.waitUntilFinished();
  EXPECT_EQ(c.times.size(), 1100u);
}

TEST(PacedSource, StopEndsARealTimeRunPromptly) {
  drivers::PacedSource source("ticks", std::make_unique<TickProducer>(100000));  // 1000 s
  source.setSpeed(1.0);
  Collector c;
  source.start([&](sensors::Message&& m) { c(std::move(m)); });
  std::this_thread::sleep_for(50ms);
  const auto t0 = std::chrono::steady_clock::now();
  source.stop();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  EXPECT_FALSE(source.status().finished);
  EXPECT_FALSE(source.status().running);
}

TEST(PacedSource, CommandsReachTheProducer) {
  drivers::PacedSource source("ticks", std::make_unique<TickProducer>(20000));
  source.setSpeed(20.0);
  Collector c;
  source.start([&](sensors::Message&& m) { c(std::move(m)); });
  source.sendCommand({0.0, 0.42, 0.0});
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(5ms);
    std::lock_guard l(c.m);
    if (c.last_linear == 0.42) break;
  }
  source.stop();
  EXPECT_DOUBLE_EQ(c.last_linear, 0.42);
}
