#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/io/carmen_reader.h"

using namespace cicerone;

namespace {

using Params = std::map<std::string, std::string>;

/// A FLASER/RLASER line with the given readings and poses.
std::string laserLine(const std::string& type, const std::vector<std::string>& ranges,
                      const std::string& laser_pose, const std::string& odom_pose,
                      const std::string& ipc = "976052857.337530") {
  std::string s = type + " " + std::to_string(ranges.size());
  for (const auto& r : ranges) s += " " + r;
  return s + " " + laser_pose + " " + odom_pose + " " + ipc + " nohost 0.000246";
}

sensors::LaserScan parseScan(const std::string& line, Params params = {}) {
  auto r = io::parseCarmenLine(line, params);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  if (!r.ok() || !r.value()) return {};
  EXPECT_TRUE(std::holds_alternative<sensors::LaserScan>(*r.value()));
  return std::get<sensors::LaserScan>(*r.value());
}

std::string parseError(const std::string& line) {
  Params params;
  auto r = io::parseCarmenLine(line, params);
  EXPECT_FALSE(r.ok()) << line;
  return r.ok() ? "" : r.error().message;
}

}  // namespace

TEST(CarmenLine, FlaserFromTheIntelLog) {
  // The first FLASER line of intel.clf (its readings shortened to the first and last few is
  // not possible: n must match, so build the 180 readings).
  std::vector<std::string> ranges(180, "2.50");
  ranges[0] = "1.07";
  ranges[90] = "81.83";
  ranges[179] = "0.20";
  const auto scan = parseScan(laserLine("FLASER", ranges, "0.000000 0.000000 -0.002458",
                                        "0.000000 0.000000 -0.002458"));
  EXPECT_EQ(scan.sensor, "front");
  EXPECT_EQ(scan.timestamp, 976052857.337530);
  ASSERT_EQ(scan.ranges.size(), 180u);
  EXPECT_EQ(scan.ranges[0], 1.07f);
  EXPECT_EQ(scan.ranges[90], 81.83f);
  EXPECT_EQ(scan.ranges[179], 0.20f);
  EXPECT_EQ(scan.angle_min, float(-std::numbers::pi / 2));
  EXPECT_EQ(scan.angle_increment, float(std::numbers::pi / 180));
  EXPECT_NEAR(scan.angle(179), 89.0 * std::numbers::pi / 180, 1e-5);
  EXPECT_EQ(scan.range_min, io::kLaserRangeMin);
  EXPECT_EQ(scan.range_max, 80.0f);
  EXPECT_TRUE(scan.isValid(0));
  EXPECT_FALSE(scan.isValid(90));  // 81.83 m: no return
  EXPECT_TRUE(scan.isValid(179));
  EXPECT_TRUE(scan.has_odometry_pose);
  EXPECT_EQ(scan.odometry_pose.x(), 0.0);
  EXPECT_EQ(scan.odometry_pose.theta(), -0.002458);
  EXPECT_NEAR(scan.T_base_laser.x(), 0.0, 1e-15);
  EXPECT_NEAR(scan.T_base_laser.y(), 0.0, 1e-15);
  EXPECT_NEAR(scan.T_base_laser.theta(), 0.0, 1e-15);
}

TEST(CarmenLine, FlaserLaserPoseBecomesTheMountingPose) {
  // Robot at (1, 2) facing +y; the laser 0.25 m ahead of it and turned by 0.1 rad.
  const double h = std::numbers::pi / 2;
  std::ostringstream laser, robot;
  laser.precision(17);
  robot.precision(17);
  laser << 1.0 << " " << 2.25 << " " << h + 0.1;
  robot << 1.0 << " " << 2.0 << " " << h;
  const auto scan = parseScan(laserLine("FLASER", {"1", "2"}, laser.str(), robot.str()));
  EXPECT_EQ(scan.odometry_pose.x(), 1.0);
  EXPECT_EQ(scan.odometry_pose.y(), 2.0);
  EXPECT_EQ(scan.odometry_pose.theta(), h);
  EXPECT_NEAR(scan.T_base_laser.x(), 0.25, 1e-12);
  EXPECT_NEAR(scan.T_base_laser.y(), 0.0, 1e-12);
  EXPECT_NEAR(scan.T_base_laser.theta(), 0.1, 1e-12);
}

TEST(CarmenLine, BeamAnglesForEvenAndOddCounts) {
  const double deg = std::numbers::pi / 180;
  const auto even = parseScan(laserLine("FLASER", {"1", "1", "1", "1"}, "0 0 0", "0 0 0"));
  EXPECT_EQ(even.angle_increment, float(45 * deg));  // 180 / 4
  EXPECT_NEAR(even.angle(3), 45 * deg, 1e-6);
  const auto odd = parseScan(laserLine("FLASER", std::vector<std::string>(181, "1"), "0 0 0",
                                       "0 0 0"));
  EXPECT_EQ(odd.angle_increment, float(deg));  // 180 / 180
  EXPECT_NEAR(odd.angle(180), 90 * deg, 1e-5);
  const auto fine = parseScan(laserLine("FLASER", std::vector<std::string>(361, "1"), "0 0 0",
                                        "0 0 0"));
  EXPECT_EQ(fine.angle_increment, float(0.5 * deg));
  const auto empty = parseScan(laserLine("FLASER", {}, "0 0 0", "0 0 0"));
  EXPECT_TRUE(empty.ranges.empty());
}

TEST(CarmenLine, RlaserIsTheRearLaser) {
  const auto scan = parseScan(laserLine("RLASER", {"3.5", "4.25"}, "-0.2 0 3.141593", "0 0 0"));
  EXPECT_EQ(scan.sensor, "rear");
  EXPECT_EQ(scan.ranges[1], 4.25f);
  EXPECT_NEAR(scan.T_base_laser.x(), -0.2, 1e-15);
  EXPECT_NEAR(std::abs(scan.T_base_laser.theta()), 3.141593, 1e-6);
}

TEST(CarmenLine, MaxRangeParamIsUsed) {
  const std::string line = laserLine("FLASER", {"49.99", "50.00"}, "0 0 0", "0 0 0");
  const auto front = parseScan(line, {{"robot_front_laser_max", "50.0"}});
  EXPECT_EQ(front.range_max, 50.0f);
  EXPECT_TRUE(front.isValid(0));
  EXPECT_FALSE(front.isValid(1));
  const auto other = parseScan(line, {{"laser_front_laser_max_range", "30"}});
  EXPECT_EQ(other.range_max, 30.0f);
  // A rear limit does not apply to the front laser, and a bad value is ignored.
  EXPECT_EQ(parseScan(line, {{"robot_rear_laser_max", "20"}}).range_max, 80.0f);
  EXPECT_EQ(parseScan(line, {{"robot_front_laser_max", "far"}}).range_max, 80.0f);
}

TEST(CarmenLine, NanAndInfReadingsAreKeptAsNoReturn) {
  const auto scan = parseScan(laserLine("FLASER", {"nan", "inf", "-nan", "1e99"}, "0 0 0",
                                        "0 0 0"));
  EXPECT_TRUE(std::isnan(scan.ranges[0]));
  EXPECT_TRUE(std::isinf(scan.ranges[1]));
  EXPECT_TRUE(std::isnan(scan.ranges[2]));
  EXPECT_TRUE(std::isinf(scan.ranges[3]));  // too large for a float
  for (std::size_t i = 0; i < 4; ++i) EXPECT_FALSE(scan.isValid(i));
}

TEST(CarmenLine, Odom) {
  Params params;
  auto r = io::parseCarmenLine(
      "ODOM -50.883999 -35.825001 2.538102 0.250000 -0.125000 0.000000 976055548.625127 nohost "
      "2691.287843",
      params);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.value().has_value());
  const auto& o = std::get<sensors::Odometry>(*r.value());
  EXPECT_EQ(o.timestamp, 976055548.625127);
  EXPECT_EQ(o.pose.x(), -50.883999);
  EXPECT_EQ(o.pose.y(), -35.825001);
  EXPECT_EQ(o.pose.theta(), 2.538102);
  EXPECT_EQ(o.linear_velocity, 0.25);
  EXPECT_EQ(o.angular_velocity, -0.125);
}

TEST(CarmenLine, TimestampIsTheNearestDoubleOfTheText) {
  Params params;
  for (const char* ts : {"976052857.337284", "70.179699", "1435.900000", "0.000001",
                         "1234567890.123456789"}) {
    const std::string line = std::string("ODOM 0 0 0 0 0 0 ") + ts + " nohost 0";
    auto r = io::parseCarmenLine(line, params);
    ASSERT_TRUE(r.ok() && r.value().has_value()) << line;
    EXPECT_EQ(sensors::timestampOf(*r.value()), std::strtod(ts, nullptr)) << ts;
  }
}

TEST(CarmenLine, RobotLaser1) {
  // 3 readings, 2 remissions; laser 0.1 m ahead of a robot at (2, 3, 0).
  const std::string line =
      "ROBOTLASER1 0 -1.570796 3.141593 1.570796 81.910000 0.010000 0 3 1.5 2.5 nan 2 0.1 0.2 "
      "2.1 3.0 0.0 2.0 3.0 0.0 0.3 0.05 0.5 0.4 0.0 1234.567891 myhost 1.5";
  Params params;
  auto r = io::parseCarmenLine(line, params);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& scan = std::get<sensors::LaserScan>(*r.value());
  EXPECT_EQ(scan.timestamp, 1234.567891);
  EXPECT_EQ(scan.angle_min, float(-1.570796));
  EXPECT_EQ(scan.angle_increment, float(1.570796));
  EXPECT_EQ(scan.range_max, float(81.91));
  ASSERT_EQ(scan.ranges.size(), 3u);
  EXPECT_EQ(scan.ranges[1], 2.5f);
  EXPECT_TRUE(std::isnan(scan.ranges[2]));
  EXPECT_EQ(scan.odometry_pose.x(), 2.0);
  EXPECT_EQ(scan.odometry_pose.y(), 3.0);
  EXPECT_NEAR(scan.T_base_laser.x(), 0.1, 1e-12);
  EXPECT_NEAR(scan.T_base_laser.y(), 0.0, 1e-12);
  EXPECT_EQ(scan.T_base_laser.theta(), 0.0);
}

TEST(CarmenLine, ParamsCommentsAndOtherMessages) {
  Params params;
  for (const char* line : {"# FLASER num_readings [range_readings]", "", "   \t ", "  # indented",
                           "PARAM robot_frontlaser_offset 0.0 nohost 0", "SYNC tag 1 nohost 2",
                           "TRUEPOS 1 2 3 4 5 6 1.0 nohost 0", "NMEA-GGA 1 2 3"}) {
    auto r = io::parseCarmenLine(line, params);
    ASSERT_TRUE(r.ok()) << line << ": " << r.error().message;
    EXPECT_FALSE(r.value().has_value()) << line;
  }
  EXPECT_EQ(params.at("robot_frontlaser_offset"), "0.0");
}

TEST(CarmenLine, WindowsLineEndingsAndTabs) {
  Params params;
  auto r = io::parseCarmenLine("ODOM\t1 2 3 0 0 0 5.5 nohost 0\r", params);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(std::get<sensors::Odometry>(*r.value()).timestamp, 5.5);
}

TEST(CarmenLine, ErrorsSayWhatIsWrong) {
  EXPECT_EQ(parseError("ODOM 1 2 3"), "ODOM: expected 10 fields, found 4");
  EXPECT_EQ(parseError("ODOM 1 2 3 0 0 0 5.5 nohost 0 extra"), "ODOM: expected 10 fields, found 11");
  EXPECT_EQ(parseError("ODOM 0 0 x 0 0 0 1.0 nohost 0"),
            "ODOM: field 4 (theta) is not a number: 'x'");
  EXPECT_EQ(parseError("ODOM 0 0 0 0 0 0 nan nohost 0"),
            "ODOM: field 8 (ipc_timestamp) is not finite: 'nan'");
  EXPECT_EQ(parseError("ODOM 0 0 0 0 0 0 1e999 nohost 0"),
            "ODOM: field 8 (ipc_timestamp) is out of range: '1e999'");
  EXPECT_EQ(parseError("ODOM 0 0 0 0 0 0 1.0 nohost zero"),
            "ODOM: field 10 (logger_timestamp) is not a number: 'zero'");
  EXPECT_EQ(parseError("FLASER 3 1 2 3 0 0 0 0 0 0 976052857.337530 nohost"),
            "FLASER: expected 14 fields, found 13");
  std::string cut = "FLASER 180";
  for (int i = 0; i < 55; ++i) cut += " 1.00";  // a line cut off after 55 readings
  EXPECT_EQ(parseError(cut), "FLASER: expected 191 fields, found 57");
  EXPECT_EQ(parseError("FLASER -3 1 2 3 0 0 0 0 0 0 1 nohost 0"),
            "FLASER: negative number of readings: -3");
  EXPECT_EQ(parseError("FLASER abc 1 2"),
            "FLASER: field 2 (number of readings) is not an integer: 'abc'");
  EXPECT_EQ(parseError("FLASER 2.5 1 2"),
            "FLASER: field 2 (number of readings) is not an integer: '2.5'");
  EXPECT_EQ(parseError("FLASER"), "FLASER: expected at least 2 fields, found 1");
  EXPECT_EQ(parseError("FLASER 99999999999999999999 1"),
            "FLASER: field 2 (number of readings) is not an integer: '99999999999999999999'");
  EXPECT_EQ(parseError("FLASER 9223372036854775807 1"),
            "FLASER: expected 9223372036854775818 fields, found 3");
  EXPECT_EQ(parseError(laserLine("FLASER", {"1.0", "1.0g"}, "0 0 0", "0 0 0")),
            "FLASER: field 4 (reading 2) is not a number: '1.0g'");
  EXPECT_EQ(parseError(laserLine("RLASER", {"1", "2"}, "0 0 0", "0 nan 0")),
            "RLASER: field 9 (odom_y) is not finite: 'nan'");
  EXPECT_EQ(parseError(laserLine("FLASER", {"1", "2"}, "0 0 0", "0 0 0", "12..5")),
            "FLASER: field 11 (ipc_timestamp) is not a number: '12..5'");
  EXPECT_EQ(parseError("ROBOTLASER1 0 -1.57 3.14 0.0174 81.9 0.01 0"),
            "ROBOTLASER1: expected at least 24 fields, found 8");
  EXPECT_EQ(parseError("ROBOTLASER1 0 -1.57 3.14 1.57 81.9 0.01 0 3 1 2 3 0 0 0 0 0 0 0 0 0 0 0 "
                       "1.0 h 0"),
            "ROBOTLASER1: expected at least 27 fields, found 26");
  EXPECT_EQ(parseError("ROBOTLASER1 0 -1.57 3.14 1.57 81.9 0.01 0 3 1 2 3 0 0 0 0 0 0 0 0 0 0 0 "
                       "0 1.0 h 0 9"),
            "ROBOTLASER1: expected 27 fields, found 28");
  EXPECT_EQ(parseError("ROBOTLASER1 0 -1.57 3.14 1.57 81.9 0.01 0 3 1 2 3 -1 0 0 0 0 0 0 0 0 0 "
                       "0 0 1.0 h 0"),
            "ROBOTLASER1: negative number of remissions: -1");
  EXPECT_EQ(parseError("PARAM lonely"), "PARAM: expected a name and a value, found 1 field(s)");
  EXPECT_EQ(parseError(std::string("\x01\x02zz 1 2", 8)),
            "not a CARMEN message name: '\\x01\\x02zz'");
  EXPECT_EQ(parseError("ODOM 0 0 " + std::string(50, '7') + "x 0 0 0 1 h 0"),
            "ODOM: field 4 (theta) is not a number: '" + std::string(32, '7') + "...'");
}
