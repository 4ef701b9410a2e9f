#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/io/carmen_reader.h"
#include "tests/core/io/io_test_util.h"

using namespace cicerone;
using io::testing::TempDir;

namespace {

/// A few hundred valid lines of every kind the reader knows.
std::string validLog(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 30.0);
  std::string s = "# header\nPARAM robot_front_laser_max 50.0 nohost 0\n";
  char buf[64];
  for (int i = 0; i < 100; ++i) {
    const double t = 1000.0 + 0.1 * i;
    std::snprintf(buf, sizeof buf, "%.6f", t);
    s += "ODOM 1.5 -2.25 0.75 0.1 0.02 0 " + std::string(buf) + " nohost 0.1\n";
    s += "FLASER 20";
    for (int k = 0; k < 20; ++k) {
      char r[16];
      std::snprintf(r, sizeof r, " %.2f", u(rng));
      s += r;
    }
    s += " 1.5 -2.25 0.75 1.5 -2.25 0.75 " + std::string(buf) + " nohost 0.2\n";
    if (i % 10 == 0) {
      s += "ROBOTLASER1 0 -1.570796 3.141593 1.570796 81.9 0.01 0 3 1.5 2.5 3.5 1 0.5 "
           "0.1 0 0 0 0 0 0.3 0.05 0.5 0.4 0.0 " + std::string(buf) + " h 0.3\n";
      s += "RLASER 2 1.0 2.0 0 0 3.14 0 0 0 " + std::string(buf) + " nohost 0.4\n";
      s += "SYNC tag\n";
    }
  }
  return s;
}

/// One random damage: change, insert or delete bytes, or cut the text off.
void mutate(std::string& s, std::mt19937& rng) {
  static const char kChars[] = " \n\r\t#-+.eE0123456789naifNAIF\x00\xff";
  static const std::string kInteresting(kChars, sizeof kChars - 1);
  auto pos = [&] { return std::uniform_int_distribution<std::size_t>(0, s.size())(rng); };
  auto byte = [&]() -> char {
    if (rng() % 2) return kInteresting[rng() % kInteresting.size()];
    return char(rng() % 256);
  };
  switch (rng() % 6) {
    case 0:
    case 1:
      if (!s.empty()) s[pos() % s.size()] = byte();
      break;
    case 2:
      s.insert(s.begin() + std::ptrdiff_t(pos()), byte());
      break;
    case 3:
      if (!s.empty()) s.erase(pos() % s.size(), 1 + rng() % 8);
      break;
    case 4:
      s.resize(pos());
      break;
    case 5: {  // repeat a piece somewhere else
      const std::size_t a = pos(), n = std::min<std::size_t>(rng() % 300, s.size() - a);
      const std::string piece = s.substr(a, n);
      s.insert(pos(), piece);
      break;
    }
  }
}

std::size_t countLines(const std::string& s) {
  const auto n = std::size_t(std::count(s.begin(), s.end(), '\n'));
  return n + (!s.empty() && s.back() != '\n' ? 1 : 0);
}

void checkMessage(const sensors::Message& m) {
  ASSERT_TRUE(std::isfinite(sensors::timestampOf(m)));
  if (const auto* scan = std::get_if<sensors::LaserScan>(&m)) {
    ASSERT_TRUE(std::isfinite(scan->odometry_pose.x()));
    ASSERT_TRUE(std::isfinite(scan->T_base_laser.theta()));
    for (std::size_t i = 0; i < scan->ranges.size(); ++i) (void)scan->isValid(i);
  }
}

}  // namespace

TEST(CarmenFuzz, MutatedLinesNeverCrashTheParser) {
  std::mt19937 rng(12345);
  const std::string base = validLog(rng);
  std::size_t errors = 0, messages = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = base;
    const int mutations = 1 + int(rng() % 20);
    for (int k = 0; k < mutations; ++k) mutate(s, rng);
    std::map<std::string, std::string> params;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find('\n', start);
      if (end == std::string::npos) end = s.size();
      auto r = io::parseCarmenLine(std::string_view(s).substr(start, end - start), params);
      if (!r.ok()) {
        ++errors;
        EXPECT_FALSE(r.error().message.empty());
      } else if (r.value()) {
        ++messages;
        checkMessage(*r.value());
      }
      start = end + 1;
    }
  }
  EXPECT_GT(errors, 1000u);  // the mutations did break lines
  EXPECT_GT(messages, 100000u);
}

TEST(CarmenFuzz, MutatedFilesNeverCrashTheReader) {
  std::mt19937 rng(777);
  TempDir dir;
  const std::string base = validLog(rng);
  const std::string path = dir.file("fuzz.clf");
  for (int iter = 0; iter < 400; ++iter) {
    std::string s = base;
    const int mutations = 1 + int(rng() % 30);
    for (int k = 0; k < mutations; ++k) mutate(s, rng);
    dir.write("fuzz.clf", s);
    const auto log = io::readCarmenLog(path);
    ASSERT_TRUE(log.ok());
    const std::size_t lines = countLines(s);
    ASSERT_EQ(log->lines, lines) << "iteration " << iter;
    for (const auto& issue : log->issues) {
      ASSERT_GE(issue.line, 1u);
      ASSERT_LE(issue.line, lines);
      ASSERT_EQ(issue.file, path);
      ASSERT_FALSE(issue.message.empty());
    }
    for (const auto& m : log->messages) checkMessage(m);
    ASSERT_TRUE(std::is_sorted(log->messages.begin(), log->messages.end(),
                               [](const auto& a, const auto& b) {
                                 return sensors::timestampOf(a) < sensors::timestampOf(b);
                               }));
  }
}
