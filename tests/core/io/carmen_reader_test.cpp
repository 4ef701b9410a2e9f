#include <bzlib.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>

#include "core/io/carmen_reader.h"
#include "tests/core/io/io_test_util.h"

using namespace cicerone;
using io::testing::sameMessage;
using io::testing::TempDir;

namespace {

std::string scanLine(double t, double x = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "FLASER 4 1.00 2.00 81.83 nan %.6f 0.000000 0.100000 %.6f 0.000000 0.100000 %.6f "
                "nohost 0.5\n",
                x, x, t);
  return buf;
}

std::string odomLine(double t, double x = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "ODOM %.6f 1.000000 0.500000 0.2 0.1 0 %.6f nohost 0.25\n", x, t);
  return buf;
}

/// A small valid log with comments and params.
std::string smallLog() {
  std::string s = "# message_name [message contents] ipc_timestamp ipc_hostname logger_timestamp\n"
                  "PARAM robot_frontlaser_offset 0.0 nohost 0\n";
  for (int i = 0; i < 20; ++i) {
    s += odomLine(100.0 + 0.1 * i, 0.01 * i);
    s += scanLine(100.05 + 0.1 * i, 0.01 * i);
  }
  return s;
}

std::vector<sensors::Message> readAll(io::CarmenReader& reader) {
  std::vector<sensors::Message> out;
  sensors::Message m;
  while (reader.next(m)) out.push_back(m);
  return out;
}

void writeGzip(const std::string& path, const std::string& text) {
  gzFile gz = gzopen(path.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), unsigned(text.size())), int(text.size()));
  ASSERT_EQ(gzclose(gz), Z_OK);
}

void appendBzip2(const std::string& path, const std::string& text, const char* mode = "wb",
                 int block_size_100k = 9) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  ASSERT_NE(f, nullptr);
  int err = BZ_OK;
  BZFILE* bz = BZ2_bzWriteOpen(&err, f, block_size_100k, 0, 0);
  ASSERT_EQ(err, BZ_OK);
  BZ2_bzWrite(&err, bz, const_cast<char*>(text.data()), int(text.size()));
  ASSERT_EQ(err, BZ_OK);
  BZ2_bzWriteClose(&err, bz, 0, nullptr, nullptr);
  ASSERT_EQ(err, BZ_OK);
  std::fclose(f);
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(CarmenReader, ReadsASmallLogInFileOrder) {
  TempDir dir;
  auto reader = io::CarmenReader::open(dir.write("small.clf", smallLog()));
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  const auto messages = readAll(**reader);
  ASSERT_EQ(messages.size(), 40u);
  EXPECT_TRUE((*reader)->issues().empty());
  EXPECT_EQ((*reader)->linesRead(), 42u);
  EXPECT_EQ((*reader)->params().at("robot_frontlaser_offset"), "0.0");
  EXPECT_EQ(sensors::timestampOf(messages[0]), 100.0);
  const auto& scan = std::get<sensors::LaserScan>(messages[3]);
  EXPECT_EQ(scan.timestamp, 100.15);
  EXPECT_EQ(scan.odometry_pose.x(), 0.01);
  EXPECT_EQ(scan.ranges[1], 2.0f);
  EXPECT_FALSE(scan.isValid(2));
  EXPECT_FALSE(scan.isValid(3));
}

TEST(CarmenReader, MalformedLinesAreSkippedWithFileAndLine) {
  TempDir dir;
  const std::string text = "# comment\n" +                                  // 1
                           odomLine(1.0) +                                   // 2
                           "ODOM 1 2 3\n"                                    // 3
                           "ODOM 0 0 x 0 0 0 1.0 nohost 0\n" +               // 4
                           scanLine(2.0) +                                   // 5
                           "FLASER 3 1 2 0 0 0 0 0 0 1.5 nohost 0\n"         // 6
                           "FLASER -3 1 2 3 0 0 0 0 0 0 1 nohost 0\n"        // 7
                           "\x01\x02zz garbage\n"                            // 8
                           "SYNC foo\n"                                      // 9
                           "\n" +                                            // 10
                           odomLine(3.0) +                                   // 11
                           "ODOM 1 2";                                       // 12, cut off
  const std::string path = dir.write("bad.clf", text);
  auto reader = io::CarmenReader::open(path);
  ASSERT_TRUE(reader.ok());
  const auto messages = readAll(**reader);
  EXPECT_EQ(messages.size(), 3u);
  EXPECT_EQ((*reader)->linesRead(), 12u);
  const auto& issues = (*reader)->issues();
  ASSERT_EQ(issues.size(), 6u);
  EXPECT_EQ(issues[0].toString(), path + ":3: ODOM: expected 10 fields, found 4");
  EXPECT_EQ(issues[1].toString(), path + ":4: ODOM: field 4 (theta) is not a number: 'x'");
  EXPECT_EQ(issues[2].toString(), path + ":6: FLASER: expected 14 fields, found 13");
  EXPECT_EQ(issues[3].toString(), path + ":7: FLASER: negative number of readings: -3");
  EXPECT_EQ(issues[4].toString(), path + ":8: not a CARMEN message name: '\\x01\\x02zz'");
  EXPECT_EQ(issues[5].toString(),
            path + ":12: ODOM: expected 10 fields, found 3 (last line, no newline at the end: "
                   "truncated?)");
  EXPECT_EQ(issues[5].file, path);
  EXPECT_EQ(issues[5].line, 12u);
}

TEST(CarmenReader, CompleteLastLineWithoutNewlineIsFine) {
  TempDir dir;
  std::string text = odomLine(1.0) + odomLine(2.0);
  text.pop_back();
  auto log = io::readCarmenLog(dir.write("nonl.clf", text));
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log->messages.size(), 2u);
  EXPECT_TRUE(log->issues.empty());
  EXPECT_EQ(log->lines, 2u);
}

TEST(CarmenReader, MissingFileIsAnErrorNamingIt) {
  const std::string path = "/nonexistent/dir/intel.clf";
  auto reader = io::CarmenReader::open(path);
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.error().message.find(path), std::string::npos) << reader.error().message;
  auto log = io::readCarmenLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_EQ(log.error().message, "cannot open '" + path + "': No such file or directory");
  TempDir dir;
  EXPECT_FALSE(io::readCarmenLog(dir.file("")).ok());  // a directory
}

TEST(CarmenReader, EmptyFileHasNoMessages) {
  TempDir dir;
  auto log = io::readCarmenLog(dir.write("empty.clf", ""));
  ASSERT_TRUE(log.ok());
  EXPECT_TRUE(log->messages.empty());
  EXPECT_TRUE(log->issues.empty());
  EXPECT_EQ(log->lines, 0u);
}

TEST(CarmenReader, GzipAndBzip2GiveTheSameMessages) {
  TempDir dir;
  const std::string text = smallLog() + "ODOM broken\n" + smallLog();
  const auto plain = io::readCarmenLog(dir.write("log.clf", text));
  ASSERT_TRUE(plain.ok());
  ASSERT_EQ(plain->messages.size(), 80u);

  writeGzip(dir.file("log.clf.gz"), text);
  writeGzip(dir.file("gzip-without-extension.clf"), text);
  appendBzip2(dir.file("log.clf.bz2"), text);
  // Two streams back to back, as parallel compressors write them.
  const std::size_t half = text.size() / 2;
  appendBzip2(dir.file("multi.clf.bz2"), text.substr(0, half));
  appendBzip2(dir.file("multi.clf.bz2"), text.substr(half), "ab");

  for (const char* name :
       {"log.clf.gz", "gzip-without-extension.clf", "log.clf.bz2", "multi.clf.bz2"}) {
    SCOPED_TRACE(name);
    const auto log = io::readCarmenLog(dir.file(name));
    ASSERT_TRUE(log.ok()) << log.error().message;
    ASSERT_EQ(log->messages.size(), plain->messages.size());
    for (std::size_t i = 0; i < log->messages.size(); ++i) {
      ASSERT_TRUE(sameMessage(log->messages[i], plain->messages[i])) << "message " << i;
    }
    EXPECT_EQ(log->lines, plain->lines);
    ASSERT_EQ(log->issues.size(), 1u);
    EXPECT_EQ(log->issues[0].line, 43u);
    EXPECT_EQ(log->issues[0].message, "ODOM: expected 10 fields, found 2");
    EXPECT_EQ(log->params, plain->params);
  }
}

TEST(CarmenReader, TruncatedCompressedFilesKeepWhatCameBefore) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 10000; ++i) text += odomLine(double(i));
  writeGzip(dir.file("full.gz"), text);
  appendBzip2(dir.file("full.bz2"), text, "wb", 1);  // 100 kB blocks: a cut keeps whole blocks
  for (const char* name : {"full.gz", "full.bz2"}) {
    SCOPED_TRACE(name);
    const std::string bytes = fileBytes(dir.file(name));
    const std::string cut = dir.write(std::string("cut-") + name, bytes.substr(0, bytes.size() / 2));
    const auto log = io::readCarmenLog(cut);
    ASSERT_TRUE(log.ok());
    EXPECT_GT(log->messages.size(), 100u);
    EXPECT_LT(log->messages.size(), 10000u);
    ASSERT_FALSE(log->issues.empty());
    EXPECT_NE(log->issues.back().message.find("unexpected end of compressed data"),
              std::string::npos)
        << log->issues.back().toString();
    for (const auto& issue : log->issues) {
      EXPECT_GE(issue.line, 1u);
      EXPECT_LE(issue.line, log->lines);
    }
  }
}

TEST(CarmenReader, OutOfOrderInputIsSortedStably) {
  TempDir dir;
  const std::string text = odomLine(3.0, 0.3) + scanLine(1.0) + odomLine(2.0, 0.2) +
                           odomLine(2.0, 0.21) + scanLine(2.0, 0.22) + odomLine(0.5, 0.05);
  const auto log = io::readCarmenLog(dir.write("ooo.clf", text));
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(log->messages.size(), 6u);
  EXPECT_EQ(log->out_of_order, 2u);  // 3.0 -> 1.0 and 2.0 -> 0.5
  std::vector<double> times;
  for (const auto& m : log->messages) times.push_back(sensors::timestampOf(m));
  EXPECT_EQ(times, (std::vector<double>{0.5, 1.0, 2.0, 2.0, 2.0, 3.0}));
  // Equal timestamps keep file order.
  EXPECT_EQ(std::get<sensors::Odometry>(log->messages[2]).pose.x(), 0.2);
  EXPECT_EQ(std::get<sensors::Odometry>(log->messages[3]).pose.x(), 0.21);
  EXPECT_EQ(std::get<sensors::LaserScan>(log->messages[4]).odometry_pose.x(), 0.22);
}

TEST(CarmenReader, RepeatedLargestReadingBecomesTheMaxRange) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 20; ++i) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "FLASER 4 1.00 50.00 %.2f 81.83 0 0 0 0 0 0 %d.0 nohost 0\n", 10.0 + i, i);
    text += buf;
  }
  auto log = io::readCarmenLog(dir.write("sentinel.clf", text));
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log->detected_max_range.at("front"), 50.0f);
  const auto& scan = std::get<sensors::LaserScan>(log->messages[0]);
  EXPECT_EQ(scan.range_max, 50.0f);
  EXPECT_TRUE(scan.isValid(0));
  EXPECT_FALSE(scan.isValid(1));
  EXPECT_TRUE(scan.isValid(2));

  // Too few repeats: the largest reading is a real return.
  text = "FLASER 2 1.00 50.00 0 0 0 0 0 0 1.0 nohost 0\n";
  log = io::readCarmenLog(dir.write("few.clf", text));
  ASSERT_TRUE(log.ok());
  EXPECT_TRUE(log->detected_max_range.empty());
  EXPECT_EQ(std::get<sensors::LaserScan>(log->messages[0]).range_max, 80.0f);
}
