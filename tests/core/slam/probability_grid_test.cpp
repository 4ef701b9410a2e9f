#include "core/slam/probability_grid.h"

#include <gtest/gtest.h>

#include "core/slam/range_data_inserter.h"

using namespace cicerone;
using namespace cicerone::slam;

namespace {

RangeData beam(Eigen::Vector2f end, bool hit) {
  RangeData d;
  d.origin = {0.025f, 0.025f};
  (hit ? d.returns : d.misses).push_back(end);
  return d;
}

}  // namespace

TEST(ProbabilityGrid, UnknownUntilUpdated) {
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 16);
  EXPECT_FALSE(g.isKnown(g.cellIndex({0.1, 0.1})));
  EXPECT_FLOAT_EQ(g.probability(g.cellIndex({0.1, 0.1})), ProbabilityGrid::kMinProbability);
  EXPECT_FLOAT_EQ(g.probability({-5, 3}), ProbabilityGrid::kMinProbability);  // outside
}

TEST(RangeDataInserter, FourRegionsOfOneBeam) {
  GridOptions options;
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 16);
  RangeDataInserter inserter(options);
  inserter.insert(beam({2.025f, 0.025f}, true), g);
  // 1. free before the hit: the miss update, p = 0.49.
  for (double x = 0.025; x < 1.99; x += 0.05) {
    const auto c = g.cellIndex({x, 0.025});
    ASSERT_TRUE(g.isKnown(c)) << x;
    EXPECT_NEAR(g.probability(c), options.miss_probability, 1e-3) << x;
  }
  // 2. occupied at the hit: p = 0.55.
  EXPECT_NEAR(g.probability(g.cellIndex({2.025, 0.025})), options.hit_probability, 1e-3);
  // 3. unknown behind the hit, 4. unknown outside the beam.
  EXPECT_FALSE(g.isKnown(g.cellIndex({2.125, 0.025})));
  EXPECT_FALSE(g.isKnown(g.cellIndex({3.0, 0.025})));
  EXPECT_FALSE(g.isKnown(g.cellIndex({1.0, 0.5})));
  EXPECT_FALSE(g.isKnown(g.cellIndex({-0.5, 0.025})));
}

TEST(RangeDataInserter, MaxRangeBeamOnlyClears) {
  GridOptions options;
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 16);
  RangeDataInserter inserter(options);
  inserter.insert(beam({0.025f, 1.525f}, false), g);
  for (double y = 0.025; y < 1.55; y += 0.05) {
    EXPECT_NEAR(g.probability(g.cellIndex({0.025, y})), options.miss_probability, 1e-3) << y;
  }
  EXPECT_FALSE(g.isKnown(g.cellIndex({0.025, 1.625})));
}

TEST(RangeDataInserter, BayesianUpdateAccumulatesAndClamps) {
  GridOptions options;
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 16);
  RangeDataInserter inserter(options);
  const auto hit = g.cellIndex({1.025, 0.025});
  const auto free = g.cellIndex({0.525, 0.025});
  inserter.insert(beam({1.025f, 0.025f}, true), g);
  inserter.insert(beam({1.025f, 0.025f}, true), g);
  // Two hits: log-odds add up, odds = (p_hit / (1 - p_hit))^2.
  const double p = options.hit_probability;
  const double odds = std::pow(p / (1 - p), 2);
  EXPECT_NEAR(g.probability(hit), odds / (1 + odds), 2e-3);
  EXPECT_NEAR(g.logOdds(hit), 2 * std::log(p / (1 - p)), 2e-3);
  for (int i = 0; i < 200; ++i) inserter.insert(beam({1.025f, 0.025f}, true), g);
  EXPECT_NEAR(g.probability(hit), ProbabilityGrid::kMaxProbability, 1e-3);
  EXPECT_NEAR(g.probability(free), ProbabilityGrid::kMinProbability, 1e-3);
  // A cell keeps its ability to change: one miss lowers a saturated hit.
  RangeData through = beam({1.525f, 0.025f}, true);
  inserter.insert(through, g);
  EXPECT_LT(g.probability(hit), ProbabilityGrid::kMaxProbability);
}

TEST(RangeDataInserter, EachCellOnceperScanHitsWin) {
  GridOptions options;
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 16);
  RangeDataInserter inserter(options);
  RangeData d = beam({1.025f, 0.025f}, true);
  d.returns.push_back({1.03f, 0.03f});  // same cell twice
  d.returns.push_back({2.025f, 0.025f});  // this beam passes through the first hit cell
  inserter.insert(d, g);
  EXPECT_NEAR(g.probability(g.cellIndex({1.025, 0.025})), options.hit_probability, 1e-3);
  EXPECT_NEAR(g.probability(g.cellIndex({0.525, 0.025})), options.miss_probability, 1e-3);
}

TEST(ProbabilityGrid, GrowsAndKeepsCells) {
  GridOptions options;
  ProbabilityGrid g(0.05, Eigen::Vector2d::Zero(), 8);
  RangeDataInserter inserter(options);
  inserter.insert(beam({0.125f, 0.025f}, true), g);
  const double p = g.probability(g.cellIndex({0.125, 0.025}));
  inserter.insert(beam({-7.0f, 5.0f}, true), g);
  EXPECT_TRUE(g.contains(g.cellIndex({-7.0, 5.0})));
  EXPECT_NEAR(g.probability(g.cellIndex({0.125, 0.025})), p, 1e-6);
  EXPECT_NEAR(g.probability(g.cellIndex({-7.0, 5.0})), options.hit_probability, 1e-3);
}

TEST(TraceRay, VisitsConnectedCellsUpToTheEnd) {
  ProbabilityGrid g(0.1, Eigen::Vector2d::Zero(), 64);
  std::vector<Eigen::Array2i> cells;
  const Eigen::Vector2f a(0.05f, 0.05f), b(1.37f, -0.81f);
  traceRay(g, a, b, [&](const Eigen::Array2i& c) { cells.push_back(c); });
  ASSERT_FALSE(cells.empty());
  EXPECT_TRUE((cells.front() == g.cellIndex(a.cast<double>())).all());
  for (size_t i = 1; i < cells.size(); ++i) {
    EXPECT_EQ((cells[i] - cells[i - 1]).abs().sum(), 1);  // 4-connected steps
  }
  const auto end = g.cellIndex(b.cast<double>());
  EXPECT_EQ((end - cells.back()).abs().sum(), 1);
}
