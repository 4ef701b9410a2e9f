// bench_ham_revision: map revision without SLAM (two-way pose estimation, §V of the
// HAM-with-stereo paper) on the 17 x 10 m corridor loop of resources/worlds/loop.json. For each
// seed the simulator drives the loop once (U-nodes at the start and the corners, R-nodes by the
// session's rules); the node poses are then revised by odometry alone, by forward-only particle
// filters and by two-way estimation, and compared with the simulator's ground truth.
// Run:  build/default/tests/bench/bench_ham_revision [seeds (default 5)] [particles (default 400)]
//                                                  [observation range in m (0 = all)] [first seed (1)]
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/topology/map_revision.h"
#include "tests/core/topology/loop_revision_scenario.h"

using namespace cicerone;
using namespace cicerone::topology;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int particles = argc > 2 ? std::atoi(argv[2]) : 400;
  const double range = argc > 3 ? std::atof(argv[3]) : 0.0;  // m; 0: the lidar's own
  const int first_seed = argc > 4 ? std::atoi(argv[4]) : 1;
  const RevisionMethod methods[] = {RevisionMethod::Odometry, RevisionMethod::ForwardOnly,
                                    RevisionMethod::TwoWay};
  double sum_p[3] = {}, sum_r[3] = {};
  std::printf("%-5s %-6s %-5s %-13s %10s %10s %10s %10s %8s\n", "seed", "nodes", "U", "method",
              "mean pos", "max pos", "mean rot", "max rot", "time");
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    testing::LoopScenario scenario;
    try {
      scenario = testing::runLoopScenario(
          {.seed = std::uint64_t(seed), .observation_range = range});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seed %d: %s\n", seed, e.what());
      return 1;
    }
    int u_nodes = 0;
    for (const auto& n : scenario.data.nodes) u_nodes += n.type == NodeType::User;
    const auto truth = testing::nodeTruth(scenario);
    for (int m = 0; m < 3; ++m) {
      MapRevisionOptions options;
      options.seed = std::uint64_t(seed);
      options.estimation.filter.particles = particles;
      if (const char* v = std::getenv("BENCH_EXPONENT")) options.estimation.filter.likelihood_exponent = std::atof(v);
      if (const char* v = std::getenv("BENCH_SIGMA")) options.estimation.field.sigma = std::atof(v);
      const auto t0 = std::chrono::steady_clock::now();
      const RevisedMap revised = reviseMap(scenario.data, methods[m], options);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto e = testing::nodeErrors(revised.nodes, truth);
      if (std::getenv("BENCH_EDGES")) {
        for (size_t k = 0; k < revised.edges.size(); ++k) {
          const auto t = truth[k].between(truth[k + 1]);
          const auto& p = revised.edges[k].pose;
          std::printf("   edge %2zu %c%c steps %3d-%3d len %.2f turn %6.1f: err %.3f m %6.2f deg  sd %.3f\n", k,
                      scenario.data.nodes[k].type == NodeType::User ? 'U' : 'R',
                      scenario.data.nodes[k + 1].type == NodeType::User ? 'U' : 'R',
                      scenario.data.nodes[k].step, scenario.data.nodes[k + 1].step,
                      t.translation().norm(), geometry::radToDeg(t.theta()), p.distanceTo(t),
                      geometry::radToDeg(geometry::angleDiff(p.theta(), t.theta())),
                      std::sqrt(revised.edges[k].covariance(0, 0) + revised.edges[k].covariance(1, 1)));
        }
      }
      sum_p[m] += e.mean_position;
      sum_r[m] += e.mean_rotation;
      std::printf("%-5d %-6zu %-5d %-13s %8.3f m %8.3f m %8.2f ° %8.2f ° %6.2f s\n", seed,
                  scenario.data.nodes.size(), u_nodes, revisionMethodName(methods[m]),
                  e.mean_position, e.max_position, geometry::radToDeg(e.mean_rotation),
                  geometry::radToDeg(e.max_rotation), secs);
    }
  }
  std::printf("\nmean over %d seeds, %d particles, observations %s:\n", seeds, particles,
              range > 0 ? (std::to_string(range) + " m").c_str() : "full lidar range");
  for (int m = 0; m < 3; ++m)
    std::printf("  %-13s position %.3f m, rotation %.2f °\n", revisionMethodName(methods[m]),
                sum_p[m] / seeds, geometry::radToDeg(sum_r[m] / seeds));
  return 0;
}
