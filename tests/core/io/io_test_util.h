#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <variant>

#include "core/sensors/message.h"

namespace cicerone::io::testing {

/// A fresh directory under the test artifacts, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(CICERONE_ARTIFACTS_DIR) / "io" /
            (std::string(info->test_suite_name()) + "." + info->name() + "." +
             std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` byte for byte to `name` and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream out(p, std::ios::binary);
    out.write(text.data(), std::streamsize(text.size()));
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline bool sameRanges(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) != std::isnan(b[i])) return false;
    if (!std::isnan(a[i]) && a[i] != b[i]) return false;
  }
  return true;
}

inline bool samePose(const geometry::Pose2& a, const geometry::Pose2& b) {
  return a.x() == b.x() && a.y() == b.y() && a.theta() == b.theta();
}

/// Bit-for-bit equality of the message types a CARMEN log produces.
inline bool sameMessage(const sensors::Message& a, const sensors::Message& b) {
  if (a.index() != b.index()) return false;
  if (const auto* sa = std::get_if<sensors::LaserScan>(&a)) {
    const auto& sb = std::get<sensors::LaserScan>(b);
    return sa->timestamp == sb.timestamp && sa->sensor == sb.sensor &&
           sa->angle_min == sb.angle_min && sa->angle_increment == sb.angle_increment &&
           sa->range_min == sb.range_min && sa->range_max == sb.range_max &&
           sameRanges(sa->ranges, sb.ranges) && samePose(sa->T_base_laser, sb.T_base_laser) &&
           sa->has_odometry_pose == sb.has_odometry_pose &&
           samePose(sa->odometry_pose, sb.odometry_pose);
  }
  if (const auto* oa = std::get_if<sensors::Odometry>(&a)) {
    const auto& ob = std::get<sensors::Odometry>(b);
    return oa->timestamp == ob.timestamp && samePose(oa->pose, ob.pose) &&
           oa->linear_velocity == ob.linear_velocity &&
           oa->angular_velocity == ob.angular_velocity;
  }
  return false;
}

}  // namespace cicerone::io::testing
