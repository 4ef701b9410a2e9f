#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "drivers/log_playback_source.h"

using namespace cicerone;
using namespace std::chrono_literals;

namespace {

/// A small log in a fresh file: per 0.1 s one ODOM and one FLASER, with lines out of order and
/// one broken line.
class SmallLog {
 public:
  SmallLog() {
    path_ = std::filesystem::path(CICERONE_ARTIFACTS_DIR) /
            ("log_playback_" + std::to_string(std::random_device{}()) + ".clf");
    std::ofstream out(path_);
    out << "# test log\nPARAM robot_frontlaser_offset 0.0 nohost 0\n";
    char buf[200];
    for (int i = 0; i < kSteps; ++i) {
      const double t = 500.0 + 0.1 * i;
      std::snprintf(buf, sizeof buf, "ODOM %.2f 0 0 0.1 0 0 %.6f nohost 0\n", 0.01 * i, t);
      const std::string odom = buf;
      std::snprintf(buf, sizeof buf, "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 %.6f nohost 0\n", t + 0.05);
      const std::string scan = buf;
      out << (i % 7 == 3 ? scan + odom : odom + scan);  // some scans before their odometry
    }
    out << "ODOM broken line\n";
  }
  ~SmallLog() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  std::string path() const { return path_.string(); }
  static constexpr int kSteps = 50;

 private:
  std::filesystem::path path_;
};

struct Collector {
  std::mutex m;
  std::vector<double> times;
  int scans = 0;
  void operator()(sensors::Message&& msg) {
    std::lock_guard l(m);
    times.push_back(sensors::timestampOf(msg));
    if (std::holds_alternative<sensors::LaserScan>(msg)) ++scans;
  }
  std::size_t size() {
    std::lock_guard l(m);
    return times.size();
  }
};

}  // namespace

TEST(LogPlaybackSource, MaxSpeedDeliversEverythingInOrder) {
  SmallLog log;
  auto source = drivers::LogPlaybackSource::open(log.path());
  ASSERT_TRUE(source.ok()) << source.error().message;
  auto& s = **source;
  EXPECT_EQ(s.scanCount(), std::size_t(SmallLog::kSteps));
  EXPECT_EQ(s.odometryCount(), std::size_t(SmallLog::kSteps));
  ASSERT_EQ(s.issues().size(), 1u);
  EXPECT_EQ(s.issues()[0].line, 2u + 2u * SmallLog::kSteps + 1u);
  EXPECT_NEAR(s.duration(), 0.1 * (SmallLog::kSteps - 1) + 0.05, 1e-9);
  EXPECT_GT(s.outOfOrderCount(), 0u);

  s.setSpeed(0.0);
  Collector c;
  s.start([&](sensors::Message&& m) { c(std::move(m)); });
  s.waitUntilFinished();
  const auto st = s.status();
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.errors, 1u);
  EXPECT_EQ(st.messages, 2u * SmallLog::kSteps);
  ASSERT_EQ(c.times.size(), 2u * SmallLog::kSteps);
  EXPECT_EQ(c.scans, SmallLog::kSteps);
  EXPECT_TRUE(std::is_sorted(c.times.begin(), c.times.end()));
  EXPECT_EQ(st.start_time, 500.0);
  EXPECT_EQ(st.source_time, c.times.back());
}

TEST(LogPlaybackSource, MissingFileGivesAnErrorNamingTheFile) {
  const std::string path = "/no/such/place/run42.clf";
  auto source = drivers::LogPlaybackSource::open(path);
  ASSERT_FALSE(source.ok());
  EXPECT_NE(source.error().message.find(path), std::string::npos) << source.error().message;
}

TEST(LogPlaybackSource, PauseHoldsAndStepReleasesOneScan) {
  SmallLog log;
  auto source = drivers::LogPlaybackSource::open(log.path());
  ASSERT_TRUE(source.ok());
  auto& s = **source;
  s.setSpeed(0.0);
  s.setPaused(true);
  Collector c;
  s.start([&](sensors::Message&& m) { c(std::move(m)); });
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(c.size(), 0u);

  // Sorted, the log starts ODOM 500.00, FLASER 500.05, ODOM 500.10, ...: one step = 2 messages.
  for (int step = 1; step <= 3; ++step) {
    s.stepOnce();
    for (int i = 0; i < 200; ++i) {
      std::this_thread::sleep_for(5ms);
      std::lock_guard l(c.m);
      if (c.scans == step) break;
    }
    std::this_thread::sleep_for(30ms);
    std::lock_guard l(c.m);
    EXPECT_EQ(c.scans, step);
    EXPECT_EQ(c.times.size(), std::size_t(2 * step));
  }
  s.setPaused(false);
  s.waitUntilFinished();
  EXPECT_EQ(c.size(), 2u * SmallLog::kSteps);
}

TEST(LogPlaybackSource, RealTimeFollowsTheLogClock) {
  SmallLog log;
  auto source = drivers::LogPlaybackSource::open(log.path());
  ASSERT_TRUE(source.ok());
  auto& s = **source;
  s.setSpeed(20.0);  // 4.95 s of log in about 0.25 s
  Collector c;
  const auto t0 = std::chrono::steady_clock::now();
  s.start([&](sensors::Message&& m) { c(std::move(m)); });
  s.waitUntilFinished();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.9 * s.duration() / 20.0);
  EXPECT_LT(wall, 3.0);
  EXPECT_EQ(c.size(), 2u * SmallLog::kSteps);
}

TEST(LogPlaybackSource, IntelLogCounts) {
  auto source = drivers::LogPlaybackSource::open(CICERONE_DATASETS_DIR "/intel/intel.clf");
  ASSERT_TRUE(source.ok()) << source.error().message;
  EXPECT_EQ((*source)->scanCount(), 13631u);
  EXPECT_EQ((*source)->odometryCount(), 26915u);
  EXPECT_TRUE((*source)->issues().empty());
  EXPECT_NEAR((*source)->duration(), 2691.3, 0.1);
}
