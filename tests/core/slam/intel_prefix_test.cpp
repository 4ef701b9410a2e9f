// Integration: the whole pipeline on the first scans of the Intel Research Lab log, scored with
// the Kümmerle relations that fall inside that prefix.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/carmen_reader.h"
#include "core/slam/relations_metric.h"

using namespace cicerone;
using namespace cicerone::slam;

namespace {

const std::string kIntel = CICERONE_DATASETS_DIR "/intel/intel.clf";
const std::string kIntelRelations = CICERONE_DATASETS_DIR "/intel/intel.relations";

/// The log's messages up to (not including) scan number `scans`.
std::vector<sensors::Message> prefix(const io::CarmenLog& log, std::size_t scans) {
  std::vector<sensors::Message> out;
  std::size_t n = 0;
  for (const auto& m : log.messages) {
    if (std::holds_alternative<sensors::LaserScan>(m) && n++ == scans) break;
    out.push_back(m);
  }
  return out;
}

class IntelPrefix : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kIntel)) return;
    auto log = io::readCarmenLog(kIntel);
    ASSERT_TRUE(log.ok()) << log.error().message;
    log_ = new io::CarmenLog(std::move(*log));
  }
  static void TearDownTestSuite() {
    delete log_;
    log_ = nullptr;
  }
  void SetUp() override {
    if (!log_) GTEST_SKIP() << kIntel << " not found";
  }
  static io::CarmenLog* log_;
};
io::CarmenLog* IntelPrefix::log_ = nullptr;

}  // namespace

// The first 2500 scans (about 490 s) include the first loops around the lab. With the default
// options, shared/tools/slam_eval.py gives 0.0161 +/- 0.0101 m (max 0.074) and 0.229 deg on the
// 401 relations inside the prefix (bench_slam --max-scans 2500 --out T; slam_eval.py T
// intel.relations). The thresholds are the Intel targets (0.020 m, 0.30 deg); local
// SLAM alone is off by decimetres on the long relations of this prefix.
TEST_F(IntelPrefix, AccuracyOnTheRelationsInThePrefix) {
  const auto relations = readRelations(kIntelRelations);
  ASSERT_TRUE(relations.ok());
  const auto result = runOfflineSlam(prefix(*log_, 2500), SlamOptions{});
  ASSERT_EQ(result.trajectory.size(), 2500u);
  const RelationsError e = evaluateRelations(result.trajectory, *relations);
  EXPECT_EQ(e.used, 401u);
  EXPECT_LT(e.translation_mean, 0.020);
  EXPECT_LT(e.rotation_mean, 0.30);
  EXPECT_LT(e.translation_max, 0.15);
  EXPECT_GT(result.report.graph.loop_closures, 50u);
}

// Same input, same map, bit for bit, whatever the number of worker threads.
TEST_F(IntelPrefix, DeterministicWhateverTheThreads) {
  const auto messages = prefix(*log_, 1200);
  SlamOptions options;
  options.threads = 2;
  const auto a = runOfflineSlam(messages, options);
  options.threads = 0;  // everything in this thread
  const auto b = runOfflineSlam(messages, options);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(a.trajectory[i].pose.x(), b.trajectory[i].pose.x()) << i;
    ASSERT_EQ(a.trajectory[i].pose.y(), b.trajectory[i].pose.y()) << i;
    ASSERT_EQ(a.trajectory[i].pose.theta(), b.trajectory[i].pose.theta()) << i;
  }
  EXPECT_EQ(a.report.graph.inter_constraints, b.report.graph.inter_constraints);
}
