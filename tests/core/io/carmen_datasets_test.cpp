#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "core/io/carmen_reader.h"

using namespace cicerone;

namespace {

const std::string kIntel = CICERONE_DATASETS_DIR "/intel/intel.clf";
const std::string kAces = CICERONE_DATASETS_DIR "/aces/aces.clf";

/// First and last ipc_timestamp of ODOM/FLASER lines, found without the reader under test: the
/// third field from the end, read with strtod.
std::pair<double, double> timeSpan(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  while (std::getline(in, line)) {
    if (line.rfind("ODOM", 0) != 0 && line.rfind("FLASER", 0) != 0) continue;
    std::size_t end = line.find_last_not_of(' ');
    for (int k = 0; k < 2; ++k) end = line.find_last_not_of(' ', line.rfind(' ', end));
    const std::size_t start = line.rfind(' ', end) + 1;
    const double t = std::strtod(line.c_str() + start, nullptr);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {lo, hi};
}

struct Counts {
  std::size_t scans = 0, odometry = 0;
};

Counts count(const std::vector<sensors::Message>& messages) {
  Counts c;
  for (const auto& m : messages) {
    c.scans += std::holds_alternative<sensors::LaserScan>(m);
    c.odometry += std::holds_alternative<sensors::Odometry>(m);
  }
  return c;
}

bool sortedByTime(const std::vector<sensors::Message>& messages) {
  return std::is_sorted(messages.begin(), messages.end(), [](const auto& a, const auto& b) {
    return sensors::timestampOf(a) < sensors::timestampOf(b);
  });
}

}  // namespace

TEST(CarmenDatasets, IntelLog) {
  const auto log = io::readCarmenLog(kIntel);
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_TRUE(log->issues.empty()) << log->issues.front().toString();
  const Counts c = count(log->messages);
  EXPECT_EQ(c.scans, 13631u);
  EXPECT_EQ(c.odometry, 26915u);
  EXPECT_EQ(log->lines, 9u + 2u + 26915u + 13631u);
  EXPECT_EQ(log->params.size(), 2u);
  EXPECT_EQ(log->params.at("robot_frontlaser_offset"), "0.0");
  // Out of order among all messages (file order); 631 of the scan lines are out of order with
  // respect to the scan before them (checked below).
  EXPECT_EQ(log->out_of_order, 889u);
  EXPECT_TRUE(sortedByTime(log->messages));
  EXPECT_TRUE(log->detected_max_range.empty());  // 81.83 m misses are above the 80 m default

  const auto [first, last] = timeSpan(kIntel);
  EXPECT_EQ(sensors::timestampOf(log->messages.front()), first);
  EXPECT_EQ(sensors::timestampOf(log->messages.back()), last);
  EXPECT_EQ(first, 976052857.337284);
  EXPECT_EQ(last, 976055548.633890);
  EXPECT_NEAR(last - first, 2691.0, 1.0);  // PROVENANCE.md: 2691 s

  std::size_t misses = 0, valid = 0;
  for (const auto& m : log->messages) {
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan) continue;
    ASSERT_EQ(scan->ranges.size(), 180u);
    EXPECT_EQ(scan->range_max, 80.0f);
    for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
      if (scan->ranges[i] == 81.83f) ++misses;
      if (scan->isValid(i)) {
        ++valid;
        ASSERT_LE(scan->ranges[i], 26.4f);
        ASSERT_GE(scan->ranges[i], 0.2f);
      }
    }
  }
  EXPECT_EQ(misses, 68313u);  // PROVENANCE.md
  EXPECT_EQ(valid, 13631u * 180u - 68313u);
}

TEST(CarmenDatasets, IntelScansOutOfOrderInFileOrder) {
  auto reader = io::CarmenReader::open(kIntel);
  ASSERT_TRUE(reader.ok());
  sensors::Message m;
  double previous = -1.0;
  std::size_t out_of_order = 0, scans = 0;
  bool first_checked = false;
  while ((*reader)->next(m)) {
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan) continue;
    ++scans;
    if (!first_checked) {
      // The first FLASER line: "FLASER 180 1.07 1.07 1.08 ... 0.000000 0.000000 -0.002458
      // 0.000000 0.000000 -0.002458 976052857.337530 nohost 0.000246".
      first_checked = true;
      EXPECT_EQ(scan->timestamp, 976052857.337530);
      EXPECT_EQ(scan->ranges[0], 1.07f);
      EXPECT_EQ(scan->ranges[2], 1.08f);
      EXPECT_EQ(scan->odometry_pose.theta(), -0.002458);
      EXPECT_EQ(scan->T_base_laser.x(), 0.0);
      EXPECT_EQ(scan->T_base_laser.theta(), 0.0);
    }
    if (scan->timestamp < previous) ++out_of_order;
    previous = scan->timestamp;
  }
  EXPECT_EQ(scans, 13631u);
  EXPECT_EQ(out_of_order, 631u);  // PROVENANCE.md
}

TEST(CarmenDatasets, AcesLog) {
  const auto log = io::readCarmenLog(kAces);
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_TRUE(log->issues.empty()) << log->issues.front().toString();
  const Counts c = count(log->messages);
  EXPECT_EQ(c.scans, 7374u);
  EXPECT_EQ(c.odometry, 7375u);
  EXPECT_EQ(log->lines, 9u + 4u + 7375u + 7374u);
  EXPECT_EQ(log->params.size(), 4u);
  EXPECT_EQ(log->params.at("simulator_num_readings"), "180");
  // Each message type is time-sorted in the file, but a scan is often stamped after the ODOM
  // line that follows it: 161 messages are earlier than the line before.
  EXPECT_EQ(log->out_of_order, 161u);
  EXPECT_TRUE(sortedByTime(log->messages));

  const auto [first, last] = timeSpan(kAces);
  EXPECT_EQ(sensors::timestampOf(log->messages.front()), first);
  EXPECT_EQ(sensors::timestampOf(log->messages.back()), last);
  EXPECT_NEAR(last - first, 1365.72, 0.01);

  // 50.00 m is this log's "no return": found in the data and applied as range_max.
  EXPECT_EQ(log->detected_max_range.at("front"), 50.0f);
  std::size_t misses = 0;
  float largest_valid = 0.0f;
  for (const auto& m : log->messages) {
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan) continue;
    EXPECT_EQ(scan->range_max, 50.0f);
    for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
      if (scan->ranges[i] == 50.0f) ++misses;
      if (scan->isValid(i)) largest_valid = std::max(largest_valid, scan->ranges[i]);
    }
  }
  EXPECT_EQ(misses, 11139u);               // PROVENANCE.md
  EXPECT_EQ(largest_valid, 49.91f);        // the 2nd-largest value
}
