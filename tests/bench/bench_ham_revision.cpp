// bench_ham_revision: map revision without SLAM (two-way pose estimation, §V of the
// HAM-with-stereo paper) on the 17 x 10 m corridor loop of resources/worlds/loop.json. For each
// seed the simulator drives the loop once (U-nodes at the start and the corners, R-nodes by the
// session's rules); the node poses are then revised by odometry alone, by forward-only particle
// filters and by two-way estimation, chained along the path as in the paper and, as an addition,
// with the loop closed (the last node matched to the first, pose graph), and compared with the
// simulator's ground truth (docs/ham-revision.md).
// Run:  build/default/tests/bench/bench_ham_revision [seeds (5)] [particles (400)]
//                                                  [observation range in m (0 = all)] [first seed
//                                                  (1)]
// BENCH_EDGES=1 also prints each edge's error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/topology/loop_closure.h"
#include "core/topology/map_revision.h"
#include "tests/core/topology/loop_revision_scenario.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

void printEdges(const testing::LoopScenario& scenario, const RevisedMap& revised,
                const std::vector<geometry::Pose2>& truth) {
  for (size_t k = 0; k < revised.edges.size(); ++k) {
    const auto t = truth[k].between(truth[k + 1]);
    const auto& p = revised.edges[k].pose;
    std::printf(
        "   edge %2zu %c%c dumps %3d-%3d  %.2f m %6.1f °: error %.3f m %6.2f °, sd %.3f m\n", k,
        scenario.data.nodes[k].type == NodeType::User ? 'U' : 'R',
        scenario.data.nodes[k + 1].type == NodeType::User ? 'U' : 'R', scenario.data.nodes[k].step,
        scenario.data.nodes[k + 1].step, t.translation().norm(), geometry::radToDeg(t.theta()),
        p.distanceTo(t), geometry::radToDeg(geometry::angleDiff(p.theta(), t.theta())),
        std::sqrt(revised.edges[k].covariance(0, 0) + revised.edges[k].covariance(1, 1)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int particles = argc > 2 ? std::atoi(argv[2]) : 400;
  const double range = argc > 3 ? std::atof(argv[3]) : 0.0;  // m; 0: the lidar's own
  const int first_seed = argc > 4 ? std::atoi(argv[4]) : 1;
  const RevisionMethod methods[] = {RevisionMethod::Odometry, RevisionMethod::ForwardOnly,
                                    RevisionMethod::TwoWay};
  // [method][0: chained, 1: loop closed]
  double sum_p[3][2] = {}, sum_r[3][2] = {};
  std::printf("%-5s %-6s %-13s %-8s %10s %10s %10s %10s %8s\n", "seed", "nodes", "method", "map",
              "mean pos", "max pos", "mean rot", "max rot", "time");
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    testing::LoopScenario scenario;
    try {
      scenario =
          testing::runLoopScenario({.seed = std::uint64_t(seed), .observation_range = range});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seed %d: %s\n", seed, e.what());
      return 1;
    }
    const auto truth = testing::nodeTruth(scenario);
    const auto m0 = std::chrono::steady_clock::now();
    const auto closure = matchSamePlace(scenario.data);
    const double match_secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m0).count();
    if (!closure) {
      std::fprintf(stderr, "seed %d: the loop has no same-place nodes\n", seed);
      return 1;
    }
    {
      const auto [a, b] = *scenario.data.same_place;
      const auto t = truth[size_t(a)].between(truth[size_t(b)]);
      std::printf("%-5d closing edge from the local maps: error %.3f m %.2f ° (%.2f s)\n", seed,
                  closure->pose.distanceTo(t),
                  geometry::radToDeg(geometry::angleDiff(closure->pose.theta(), t.theta())),
                  match_secs);
    }
    for (int m = 0; m < 3; ++m) {
      MapRevisionOptions options;
      options.seed = std::uint64_t(seed);
      options.estimation.filter.particles = particles;
      const auto t0 = std::chrono::steady_clock::now();
      const RevisedMap revised = reviseMap(scenario.data, methods[m], options);
      const auto t1 = std::chrono::steady_clock::now();
      const auto closed = closeLoop(scenario.data, revised, *closure);
      const auto t2 = std::chrono::steady_clock::now();
      if (std::getenv("BENCH_EDGES")) printEdges(scenario, revised, truth);
      const std::vector<geometry::Pose2>* maps[2] = {&revised.nodes, &closed};
      const double secs[2] = {std::chrono::duration<double>(t1 - t0).count(),
                              std::chrono::duration<double>(t2 - t1).count()};
      for (int c = 0; c < 2; ++c) {
        const auto e = testing::nodeErrors(*maps[c], truth);
        sum_p[m][c] += e.mean_position / seeds;
        sum_r[m][c] += e.mean_rotation / seeds;
        std::printf("%-5d %-6zu %-13s %-8s %8.3f m %8.3f m %8.2f ° %8.2f ° %6.2f s\n", seed,
                    scenario.data.nodes.size(), revisionMethodName(methods[m]),
                    c == 0 ? "chained" : "closed", e.mean_position, e.max_position,
                    geometry::radToDeg(e.mean_rotation), geometry::radToDeg(e.max_rotation),
                    secs[c]);
      }
    }
  }
  std::printf("\nmean over seeds %d-%d, %d particles, observations %s:\n", first_seed,
              first_seed + seeds - 1, particles,
              range > 0 ? (std::to_string(range) + " m").c_str() : "full lidar range");
  for (int m = 0; m < 3; ++m)
    for (int c = 0; c < 2; ++c)
      std::printf("  %-13s %-8s position %.3f m, rotation %.2f °\n", revisionMethodName(methods[m]),
                  c == 0 ? "chained" : "closed", sum_p[m][c], geometry::radToDeg(sum_r[m][c]));
  return 0;
}
