#include "core/slam/pose_graph_optimizer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>

using namespace cicerone;
using namespace cicerone::slam;
using geometry::Pose2;

namespace {

/// Deterministic noise in [-1, 1] (a fixed LCG: the same on every platform).
struct Noise {
  uint64_t state = 12345;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53) * 2.0 - 1.0;
  }
};

/// A loop of 60 nodes on a circle of radius 5 m, 6 submaps of 20 nodes overlapping by half,
/// intra-submap constraints with a little noise, and loop closures of the last nodes in submap 0.
struct Loop {
  static constexpr int kNodes = 60;
  Loop() {
    Noise noise;
    for (int i = 0; i < kNodes; ++i) {
      const double a = 2 * std::numbers::pi * i / kNodes;
      truth_nodes.emplace_back(5 * std::cos(a), 5 * std::sin(a), a + std::numbers::pi / 2);
    }
    for (int k = 0; k < kNodes / 10; ++k) truth_submaps.push_back(truth_nodes[size_t(10 * k)]);
    auto add = [&](int s, int n, Constraint::Kind kind, double sigma_t, double sigma_r) {
      Constraint c;
      c.submap = s;
      c.node = n;
      const Pose2 rel = truth_submaps[size_t(s)].between(truth_nodes[size_t(n)]);
      c.relative = Pose2(rel.x() + 0.5 * sigma_t * noise(), rel.y() + 0.5 * sigma_t * noise(),
                         rel.theta() + 0.5 * sigma_r * noise());
      c.translation_sigma = sigma_t;
      c.rotation_sigma = sigma_r;
      c.kind = kind;
      constraints.push_back(c);
    };
    for (int n = 0; n < kNodes; ++n) {
      add(n / 10, n, Constraint::Kind::kIntraSubmap, 0.02, 0.01);
      if (n / 10 > 0) add(n / 10 - 1, n, Constraint::Kind::kIntraSubmap, 0.02, 0.01);
    }
    for (int n = 55; n < kNodes; ++n) add(0, n, Constraint::Kind::kLoopClosure, 0.02, 0.01);
    // Initial guess: odometry-like drift that grows along the loop.
    for (int i = 0; i < kNodes; ++i) {
      nodes.push_back(Pose2(0.02 * i, -0.015 * i, 0.006 * i) * truth_nodes[size_t(i)]);
    }
    for (int k = 0; k < int(truth_submaps.size()); ++k) {
      submaps.push_back(Pose2(0.2 * k, -0.15 * k, 0.06 * k) * truth_submaps[size_t(k)]);
    }
  }
  double maxError() const {
    double e = 0;
    for (int i = 0; i < kNodes; ++i) {
      e = std::max(e, nodes[size_t(i)].distanceTo(truth_nodes[size_t(i)]));
      e = std::max(e, std::abs(geometry::angleDiff(nodes[size_t(i)].theta(),
                                                   truth_nodes[size_t(i)].theta())));
    }
    return e;
  }

  std::vector<Pose2> truth_nodes, truth_submaps, nodes, submaps;
  std::vector<Constraint> constraints;
};

}  // namespace

TEST(PoseGraphOptimizer, ClosesASyntheticLoop) {
  Loop loop;
  EXPECT_GT(loop.maxError(), 0.5);
  const auto summary = optimizePoseGraph(loop.submaps, loop.nodes, loop.constraints,
                                         OptimizationOptions{}, LoopClosureOptions{}, 100);
  EXPECT_EQ(summary.rejected, 0);
  EXPECT_LT(loop.maxError(), 0.03);
}

TEST(PoseGraphOptimizer, OneWrongLoopClosureDoesNotWreckTheMap) {
  Loop loop;
  Constraint wrong;
  wrong.submap = 0;
  wrong.node = 30;  // the far side of the circle, "matched" 2.5 m off
  wrong.relative = loop.truth_submaps[0].between(loop.truth_nodes[30]) * Pose2(2.0, -1.5, 0.5);
  wrong.kind = Constraint::Kind::kLoopClosure;
  loop.constraints.push_back(wrong);
  const auto summary = optimizePoseGraph(loop.submaps, loop.nodes, loop.constraints,
                                         OptimizationOptions{}, LoopClosureOptions{}, 100);
  EXPECT_GE(summary.rejected, 1);
  EXPECT_FALSE(loop.constraints.back().active);
  for (size_t i = 0; i + 1 < loop.constraints.size(); ++i) {
    EXPECT_TRUE(loop.constraints[i].active) << i;
  }
  EXPECT_LT(loop.maxError(), 0.03);
}

TEST(PoseGraphOptimizer, ConstraintSigmasIsZeroForAnExactConstraint) {
  Constraint c;
  c.relative = Pose2(1, 2, 0.3);
  const Pose2 s(0.5, -1, 1.0);
  EXPECT_NEAR(constraintSigmas(s, s * c.relative, c), 0.0, 1e-9);
  EXPECT_NEAR(constraintSigmas(s, s * c.relative * Pose2(0.02, 0, 0), c), 1.0, 1e-9);
}

namespace {

/// The loop without its closures: an open chain from the fixed submap 0, solved once.
Loop openChain() {
  Loop chain;
  std::erase_if(chain.constraints, [](const Constraint& c) { return c.kind == Constraint::Kind::kLoopClosure; });
  optimizePoseGraph(chain.submaps, chain.nodes, chain.constraints, OptimizationOptions{}, LoopClosureOptions{}, 100);
  return chain;
}

}  // namespace

TEST(PoseGraphOptimizer, APriorHoldsItsNodeWhereTheCuratorPutItAndTheMapAroundFollows) {
  Loop chain = openChain();
  const std::vector<Pose2> before_nodes = chain.nodes, before_submaps = chain.submaps;
  const int moved = 45;
  const Eigen::Vector2d shift(0.3, -0.25);
  const Eigen::Vector2d target = before_nodes[moved].translation() + shift;
  optimizePoseGraph(chain.submaps, chain.nodes, chain.constraints, OptimizationOptions{},
                    LoopClosureOptions{}, 100, {PosePrior{moved, target}});
  EXPECT_LT((chain.nodes[moved].translation() - target).norm(), 0.005);
  // Its neighbours in the same submaps move along, nearly as far.
  for (int n : {43, 44, 46, 47}) {
    const Eigen::Vector2d d = chain.nodes[size_t(n)].translation() - before_nodes[size_t(n)].translation();
    EXPECT_GT(d.dot(shift.normalized()), 0.8 * shift.norm()) << n;
  }
  // The map's frame stays: submap 0 is held, and its nodes barely move.
  EXPECT_LT(chain.submaps[0].distanceTo(before_submaps[0]), 1e-9);
  for (int n = 0; n < 5; ++n) EXPECT_LT(chain.nodes[size_t(n)].distanceTo(before_nodes[size_t(n)]), 0.02) << n;
  // The chain bends over its whole length (0.39 m over 23 m: 3.5 sigma at the stiffest joint,
  // next to the fixed submap), and the moved node does not tear away from its submaps.
  for (const Constraint& c : chain.constraints) {
    const double sigmas = constraintSigmas(chain.submaps[size_t(c.submap)], chain.nodes[size_t(c.node)], c);
    EXPECT_LT(sigmas, c.node == moved ? 1.5 : 4.0) << "submap " << c.submap << " node " << c.node;
  }
}

TEST(PoseGraphOptimizer, APriorWhereTheNodeAlreadyIsChangesNothing) {
  Loop chain = openChain();
  const std::vector<Pose2> before = chain.nodes;
  optimizePoseGraph(chain.submaps, chain.nodes, chain.constraints, OptimizationOptions{},
                    LoopClosureOptions{}, 100, {PosePrior{30, before[30].translation()}});
  for (size_t n = 0; n < before.size(); ++n) EXPECT_LT(chain.nodes[n].distanceTo(before[n]), 1e-3) << n;
}

TEST(PoseGraphOptimizer, PriorsOnUnknownNodesOrOnTheFirstSubmapAreIgnored) {
  Loop chain = openChain();
  const std::vector<Pose2> before = chain.nodes;
  optimizePoseGraph(chain.submaps, chain.nodes, chain.constraints, OptimizationOptions{},
                    LoopClosureOptions{}, 100,
                    {PosePrior{-1, Eigen::Vector2d(9, 9)}, PosePrior{Loop::kNodes, Eigen::Vector2d(9, 9)},
                     PosePrior{30, Eigen::Vector2d(9, 9), 0.0},
                     // In the first submap, the map's frame: it cannot move, nor tear its node off.
                     PosePrior{12, before[12].translation() + Eigen::Vector2d(0.3, 0)}});
  for (size_t n = 0; n < before.size(); ++n) EXPECT_LT(chain.nodes[n].distanceTo(before[n]), 1e-3) << n;
}
