#include "core/io/journal_writer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "core/io/session_store.h"
#include "io_test_util.h"

namespace cicerone::io {
namespace {

using Clock = std::chrono::steady_clock;

TEST(JournalWriter, RecordNeverWaitsForTheDisk) {
  testing::TempDir dir;
  const std::string path = dir.file("fast.cicerone");
  ASSERT_TRUE(SessionStore::create(path).ok());
  auto writer = JournalWriter::open(path);
  ASSERT_TRUE(writer.ok());
  sensors::LaserScan scan;
  scan.ranges.assign(361, 4.0f);
  const auto started = Clock::now();
  for (int i = 0; i < 20000; ++i) {
    scan.timestamp = i / 75.0;
    (*writer)->record(std::make_shared<const sensors::Message>(scan));
  }
  const double queued = std::chrono::duration<double>(Clock::now() - started).count();
  (*writer)->flush();
  const auto stats = (*writer)->stats();
  EXPECT_EQ(stats.records, 20000u);
  EXPECT_EQ(stats.backlog, 0u);
  EXPECT_EQ(stats.failed_transactions, 0u);
  // Not a timing test of the disk: queueing is a copy of a pointer, far below encoding.
  EXPECT_LT(queued, 1.0);
}

// A writer killed with SIGKILL in the middle of a session: everything recorded more than one
// second before the kill is in the file, in order, and the file opens.
TEST(JournalWriter, AKilledWriterLosesAtMostTheLastSecond) {
  testing::TempDir dir;
  const std::string path = dir.file("killed.cicerone");
  ASSERT_TRUE(SessionStore::create(path).ok());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto writer = JournalWriter::open(path);
    if (!writer.ok()) _exit(3);
    const auto t0 = Clock::now();
    for (int i = 0;; ++i) {
      sensors::Odometry o;
      o.timestamp = std::chrono::duration<double>(Clock::now() - t0).count();  // wall time of recording
      o.pose = {double(i), 0, 0};
      (*writer)->record(std::make_shared<const sensors::Message>(o));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(2300));
  const double killed_at = std::chrono::duration<double>(Clock::now() - t0).count();
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  auto store = SessionStore::open(path, SessionStore::Mode::ReadOnly);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto records = (*store)->readJournal(0, 100000);
  ASSERT_TRUE(records.ok());
  ASSERT_FALSE(records->empty());
  double last = 0.0;
  for (std::size_t i = 0; i < records->size(); ++i) {
    const auto& r = (*records)[i];
    auto m = decodeMessage(r.kind, r.payload.data(), r.payload.size(), (*store)->where(r.seq));
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(std::get<sensors::Odometry>(*m).pose.x(), double(i)) << "a record is missing";
    last = r.stamp;
  }
  // The child's clock started a little after ours, so this is conservative.
  EXPECT_GT(last, killed_at - 1.0) << "lost more than the last second";
}

}  // namespace
}  // namespace cicerone::io
