// Map revision without SLAM on the simulated 17 x 10 m corridor loop (resources/worlds/
// loop.json), scored against the simulator's ground truth: the targets of issue #5 (mean node
// error below 0.30 m and 10°, two-way better than forward-only). Seeds 1–8 are fixed; the
// figures are those of bench_ham_revision (docs/ham-revision.md).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/topology/loop_closure.h"
#include "core/topology/map_revision.h"
#include "tests/core/topology/loop_revision_scenario.h"

using namespace cicerone;
using namespace cicerone::topology;

TEST(LoopRevision, TwoWayReachesThePapersFiguresAndBeatsForwardOnly) {
  constexpr int kSeeds = 8;
  double position[3] = {}, rotation[3] = {};
  double closed_position = 0.0, closed_rotation = 0.0, closure_error = 0.0;
  const RevisionMethod methods[] = {RevisionMethod::Odometry, RevisionMethod::ForwardOnly,
                                    RevisionMethod::TwoWay};
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto scenario = topology::testing::runLoopScenario({.seed = std::uint64_t(seed)});
    // The session's rules: U-nodes at the start and the four corners, R-nodes 2-3 m apart.
    ASSERT_GE(scenario.data.nodes.size(), 18u);
    EXPECT_NEAR(scenario.path_length, 46.0, 2.0);
    const auto truth = topology::testing::nodeTruth(scenario);
    for (int m = 0; m < 3; ++m) {
      MapRevisionOptions options;
      options.seed = std::uint64_t(seed);
      const RevisedMap revised = reviseMap(scenario.data, methods[m], options);
      const auto e = topology::testing::nodeErrors(revised.nodes, truth);
      position[m] += e.mean_position / kSeeds;
      rotation[m] += e.mean_rotation / kSeeds;
      if (methods[m] != RevisionMethod::TwoWay) continue;
      // The addition to the paper: the last node matched to the first, the loop optimised.
      const auto closure = matchSamePlace(scenario.data);
      ASSERT_TRUE(closure);
      const auto [a, b] = *scenario.data.same_place;
      closure_error = std::max(
          closure_error, closure->pose.distanceTo(truth[size_t(a)].between(truth[size_t(b)])));
      const auto c =
          topology::testing::nodeErrors(closeLoop(scenario.data, revised, *closure), truth);
      closed_position += c.mean_position / kSeeds;
      closed_rotation += c.mean_rotation / kSeeds;
    }
  }
  const int odometry = 0, forward = 1, two_way = 2;
  RecordProperty("two_way_position_m", std::to_string(position[two_way]));
  EXPECT_GT(position[odometry], 1.0);  // the biased odometer really is bad
  EXPECT_LT(position[two_way], 0.30);
  EXPECT_LT(geometry::radToDeg(rotation[two_way]), 10.0);
  EXPECT_LT(position[two_way], position[forward]);
  EXPECT_LT(rotation[two_way], rotation[forward]);
  EXPECT_LT(closure_error, 0.05);
  EXPECT_LT(closed_position, position[two_way]);
  EXPECT_LT(closed_rotation, rotation[two_way]);
}

TEST(LoopRevision, ScenarioIsDeterministic) {
  const auto a = topology::testing::runLoopScenario({.seed = 3});
  const auto b = topology::testing::runLoopScenario({.seed = 3});
  ASSERT_EQ(a.data.steps.size(), b.data.steps.size());
  ASSERT_EQ(a.data.nodes.size(), b.data.nodes.size());
  const auto ra = reviseMap(a.data, RevisionMethod::TwoWay).nodes;
  const auto rb = reviseMap(b.data, RevisionMethod::TwoWay).nodes;
  for (size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(ra[k].x(), rb[k].x());
    EXPECT_EQ(ra[k].theta(), rb[k].theta());
  }
}
