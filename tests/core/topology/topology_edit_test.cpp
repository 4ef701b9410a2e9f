// The curator's corrections as edits over the computed map: they survive the robot's later
// updates (new nodes, re-optimised anchors), and undo is dropping the last one.
#include <gtest/gtest.h>

#include "core/topology/topology_edit.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

Node anchoredAt(int key, const std::string& label) {
  Node n;
  n.type = NodeType::User;
  n.label = label;
  n.anchor.key = key;
  return n;
}

// The trajectory puts anchor key k at (k, shift).
HybridMap::PoseAt trajectoryShiftedBy(double shift) {
  return [shift](int key) -> std::optional<geometry::Pose2> { return geometry::Pose2(key, shift, 0.0); };
}

}  // namespace

TEST(TopologyEdit, CorrectionsSurviveTheRobotsLaterUpdates) {
  HybridMap computed;
  const int a = computed.addNode(anchoredAt(1, "Entrance"));
  const int b = computed.addNode(anchoredAt(2, "Mill"));
  const int c = computed.addNode(anchoredAt(3, "R1"));
  const std::vector<TopologyEdit> edits{MoveNodeEdit{b, {2.0, 0.5, 0.0}},
                                        RelabelEdit{a, "Main entrance", NodeCategory::Door, "west"},
                                        RemoveNodeEdit{c}};
  computed.updatePoses(trajectoryShiftedBy(0.0));
  HybridMap edited = withEdits(computed, edits);
  EXPECT_EQ(edited.find(a)->label, "Main entrance");
  EXPECT_EQ(edited.find(a)->category, NodeCategory::Door);
  EXPECT_EQ(edited.find(c), nullptr);
  EXPECT_NEAR(edited.find(b)->pose.y(), 0.5, 1e-12);

  // The robot goes on: a new node, and a loop closure shifts the whole trajectory by 0.3 m.
  const int d = computed.addNode(anchoredAt(4, "Calm Sea"));
  computed.updatePoses(trajectoryShiftedBy(0.3));
  edited = withEdits(computed, edits);
  edited.updatePoses(trajectoryShiftedBy(0.3));
  EXPECT_NEAR(edited.find(a)->pose.y(), 0.3, 1e-12);  // follows the map
  EXPECT_NEAR(edited.find(b)->pose.y(), 0.5, 1e-12);  // stays where she put it
  EXPECT_EQ(edited.find(a)->label, "Main entrance");
  EXPECT_EQ(edited.find(c), nullptr);
  ASSERT_NE(edited.find(d), nullptr);
  // The deleted node's neighbours are joined, the new node hangs on after it.
  EXPECT_TRUE(edited.connected(b, d));
  // The computed map itself is untouched.
  EXPECT_NE(computed.find(c), nullptr);
  EXPECT_EQ(computed.find(a)->label, "Entrance");
}

TEST(TopologyEdit, UndoIsDroppingTheLastEdit) {
  HybridMap computed;
  const int a = computed.addNode(anchoredAt(1, "A"));
  const int b = computed.addNode(anchoredAt(2, "B"));
  const int c = computed.addNode(anchoredAt(3, "C"));
  computed.updatePoses(trajectoryShiftedBy(0.0));
  std::vector<TopologyEdit> edits{AddEdgeEdit{a, c}, MergeNodesEdit{a, b}};
  HybridMap edited = withEdits(computed, edits);
  EXPECT_EQ(edited.find(b), nullptr);
  EXPECT_TRUE(edited.connected(a, c));
  edits.pop_back();  // undo the merge
  edited = withEdits(computed, edits);
  ASSERT_NE(edited.find(b), nullptr);
  EXPECT_TRUE(edited.connected(a, b));
  EXPECT_TRUE(edited.connected(a, c));
  edits.pop_back();  // undo the edge
  edited = withEdits(computed, edits);
  EXPECT_FALSE(edited.connected(a, c));
  EXPECT_EQ(edited.edges().size(), computed.edges().size());
}

TEST(TopologyEdit, EditsOfVanishedNodesAreSkippedAndDescribed) {
  HybridMap computed;
  const int a = computed.addNode(anchoredAt(1, "A"));
  EXPECT_FALSE(applyEdit(computed, MoveNodeEdit{42, {}}));
  const HybridMap edited = withEdits(computed, {RemoveNodeEdit{a}, RelabelEdit{a, "gone", NodeCategory::Other, ""}});
  EXPECT_TRUE(edited.nodes().empty());
  EXPECT_EQ(describeEdit(MoveNodeEdit{a, {}}, computed), "Move A");
  EXPECT_EQ(describeEdit(MergeNodesEdit{a, 9}, computed), "Merge node 9 into A");
}
