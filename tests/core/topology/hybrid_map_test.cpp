// The hybrid map: nodes follow their anchors through re-optimisation, corrections win, and the
// path stays connected through deletes and merges.
#include <gtest/gtest.h>

#include "core/topology/guided_session.h"
#include "core/topology/hybrid_map.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

Node anchored(int key, geometry::Pose2 offset = {}) {
  Node n;
  n.anchor.key = key;
  n.offset = offset;
  return n;
}

}  // namespace

TEST(HybridMap, NodesMoveWithTheOptimisedTrajectory) {
  HybridMap map;
  const int a = map.addNode(anchored(1));
  const int b = map.addNode(anchored(2, geometry::Pose2(1.0, 0.5, 0.0)));  // 1 m ahead, 0.5 left
  ASSERT_TRUE(map.connected(a, b));
  // The trajectory says: at node 1 the robot is at the origin, at node 2 at (4, 0) facing north.
  auto first = [](int key) -> std::optional<geometry::Pose2> {
    return key < 2 ? geometry::Pose2(0, 0, 0) : geometry::Pose2(4, 0, M_PI / 2);
  };
  map.updatePoses(first);
  EXPECT_NEAR(map.find(b)->pose.x(), 3.5, 1e-12);  // left of a north-facing robot is west
  EXPECT_NEAR(map.find(b)->pose.y(), 1.0, 1e-12);
  EXPECT_NEAR(map.edges()[0].relative.x(), 3.5, 1e-12);
  // A loop closure shifts the second part of the map by 0.2 m: the node goes with it.
  auto optimised = [](int key) -> std::optional<geometry::Pose2> {
    return key < 2 ? geometry::Pose2(0, 0, 0) : geometry::Pose2(4, 0.2, M_PI / 2);
  };
  map.updatePoses(optimised);
  EXPECT_NEAR(map.find(b)->pose.y(), 1.2, 1e-12);
  // The curator moves it: her pose survives the next optimisation.
  ASSERT_TRUE(map.moveNode(b, geometry::Pose2(3.0, 1.0, 0.3)));
  map.updatePoses(first);
  EXPECT_NEAR(map.find(b)->pose.x(), 3.0, 1e-12);
  EXPECT_NEAR(map.find(b)->pose.theta(), 0.3, 1e-12);
  EXPECT_FALSE(map.moveNode(99, {}));
}

TEST(HybridMap, DeleteAndMergeKeepThePathConnected) {
  HybridMap map;
  const int a = map.addNode(anchored(1));
  const int b = map.addNode(anchored(2));
  const int c = map.addNode(anchored(3));
  const int d = map.addNode(anchored(4));
  ASSERT_TRUE(map.removeNode(b));
  EXPECT_EQ(map.find(b), nullptr);
  EXPECT_TRUE(map.connected(a, c));
  EXPECT_EQ(map.edges().size(), 2u);
  // d is c seen again: merging keeps c with d's edges, and no edge to itself.
  ASSERT_TRUE(map.addEdge(a, d));
  ASSERT_TRUE(map.mergeNodes(c, d));
  EXPECT_EQ(map.find(d), nullptr);
  EXPECT_TRUE(map.connected(a, c));
  EXPECT_EQ(map.edges().size(), 1u);  // a–c (twice collapsed into one)
  EXPECT_FALSE(map.mergeNodes(c, c));
  EXPECT_FALSE(map.addEdge(a, c));  // already there
  ASSERT_TRUE(map.relabel(c, "Sala del Trono", NodeCategory::Room, "frescoes"));
  EXPECT_EQ(map.find(c)->label, "Sala del Trono");
  // A copy is an independent state (what undo keeps).
  HybridMap before = map;
  map.removeNode(a);
  EXPECT_NE(before.find(a), nullptr);
}

TEST(GuidedSession, UserNodesBringRobotNodesAlongThePath) {
  GuidedSession session;
  double t = 0.0;
  // Every pose is its own anchor key here (a perfect robot: the trajectory is the odometry).
  std::vector<geometry::Pose2> trajectory;
  auto pose = [&](double time, geometry::Pose2 p) {
    trajectory.push_back(p);
    session.onPose(time, p, Anchor{int(trajectory.size()) - 1, {}});
  };
  // 12 m east, node THERE at the end; then 5 m north with the curator 1.5 m ahead: node HERE.
  pose(t, geometry::Pose2(0, 0, 0));
  const int entrance = session.createNodeThere(t, "Entrance", NodeCategory::Door);
  for (double x = 0.05; x <= 12.0 + 1e-9; x += 0.05) pose(t += 0.1, geometry::Pose2(x, 0, 0));
  for (double a = 0.0; a < M_PI / 2 - 1e-9; a += 0.035)
    pose(t += 0.1, geometry::Pose2(12, 0, std::min(a + 0.035, M_PI / 2)));
  for (double y = 0.05; y <= 5.0 + 1e-9; y += 0.05) pose(t += 0.1, geometry::Pose2(12, y, M_PI / 2));
  const int painting = session.createNodeHere(t, Eigen::Vector2d(1.5, 0.0), "Madonna", NodeCategory::Exhibit);
  ASSERT_GT(entrance, 0);
  ASSERT_GT(painting, entrance);

  session.map().updatePoses([&](int key) -> std::optional<geometry::Pose2> {
    if (key < 0 || key >= int(trajectory.size())) return std::nullopt;
    return trajectory[size_t(key)];
  });
  const auto& nodes = session.map().nodes();
  const Node* u = session.map().find(painting);
  ASSERT_NE(u, nullptr);
  EXPECT_NEAR(u->pose.x(), 12.0, 1e-9);  // 1.5 m ahead of a robot facing north at (12, 5)
  EXPECT_NEAR(u->pose.y(), 6.5, 1e-9);
  // R-nodes: 12 m in parts of 2.4–3 m, one at the corner, then 5 m in two: 2–3 m apart.
  int r_nodes = 0;
  bool corner = false;
  for (const auto& n : nodes) {
    if (n.type != NodeType::Robot) continue;
    ++r_nodes;
    if (std::hypot(n.pose.x() - 12.0, n.pose.y()) < 0.05) corner = true;
  }
  EXPECT_TRUE(corner);
  EXPECT_GE(r_nodes, 5);
  // Consecutive nodes along the chain are 2–3 m apart (the HERE node is off the path: skip it).
  for (const auto& e : session.map().edges()) {
    if (e.to == painting) continue;
    const double d = e.relative.translation().norm();
    EXPECT_GE(d, 2.0 - 0.15) << e.from << "→" << e.to;
    EXPECT_LE(d, 3.0 + 0.15) << e.from << "→" << e.to;
  }
  session.quit();
  EXPECT_EQ(session.createNodeThere(t + 1, "late", NodeCategory::Other), 0);
}

TEST(GuidedSession, DumpsKeepTheFrontImageAndScanAndRNodesTakeTheirs) {
  GuidedSession session;
  std::vector<geometry::Pose2> trajectory;
  double t = 0.0;
  // Each pose with its own scan and image, stamped with its time, so that we can tell them apart.
  auto pose = [&](geometry::Pose2 p) {
    trajectory.push_back(p);
    auto scan = std::make_shared<sensors::LaserScan>();
    scan->timestamp = t;
    auto image = std::make_shared<sensors::CameraFrame>();
    image->timestamp = t;
    session.onPose(t, p, Anchor{int(trajectory.size()) - 1, {}}, scan, image);
    t += 0.1;
  };
  pose(geometry::Pose2(0, 0, 0));
  session.createNodeThere(t, "start", NodeCategory::Room);
  for (double x = 0.05; x <= 8.0 + 1e-9; x += 0.05) pose(geometry::Pose2(x, 0, 0));
  session.createNodeThere(t, "end", NodeCategory::Room);
  const auto& dumps = session.dumps();
  ASSERT_GT(dumps.size(), 20u) << "every 0.3 m";
  for (const auto& d : dumps) {
    ASSERT_TRUE(d.scan);
    // The scan of that moment (a node's own dump, made between scans, keeps the newest one).
    EXPECT_LE(d.scan->timestamp, d.timestamp + 1e-9);
    EXPECT_GT(d.scan->timestamp, d.timestamp - 0.1 - 1e-9);
  }
  int r_nodes = 0;
  for (const auto& n : session.map().nodes()) {
    if (n.type != NodeType::Robot) continue;
    ++r_nodes;
    ASSERT_TRUE(n.views);
    ASSERT_EQ(n.views->views.size(), 1u) << "its front view until completion revisits it";
    EXPECT_FALSE(n.views->complete);
    ASSERT_TRUE(n.views->views[0].image);
    EXPECT_LE(n.views->views[0].image->timestamp, n.created + 1e-9) << "the image of the dump it stands on";
    EXPECT_GT(n.views->views[0].image->timestamp, n.created - 0.1 - 1e-9);
  }
  EXPECT_GE(r_nodes, 2);
  // The images no node holds are gone from the dumps (memory); the nodes keep theirs.
  int kept = 0;
  for (const auto& d : dumps) kept += d.image != nullptr;
  EXPECT_LE(kept, 1) << "only the newest dump, where the next stretch starts";
}
