// The curator's topology edits as JSON, the session's undo history: each kind comes back as it
// was, and a damaged history is an error that says where, never a crash.
#include <gtest/gtest.h>

#include "core/topology/topology_edit_json.h"
#include "tests/support/text_mutations.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

std::vector<TopologyEdit> sampleEdits() {
  return {MoveNodeEdit{3, geometry::Pose2(1.0 / 3.0, -2.75, 3.0)},
          RelabelEdit{1, "Sala \"Grande\"\n", NodeCategory::Exit, "no flash"}, RemoveNodeEdit{7},
          MergeNodesEdit{2, 5}, AddEdgeEdit{4, 9}};
}

void expectSame(const TopologyEdit& a, const TopologyEdit& b) {
  ASSERT_EQ(a.index(), b.index());
  if (auto* m = std::get_if<MoveNodeEdit>(&a)) {
    const auto& n = std::get<MoveNodeEdit>(b);
    EXPECT_EQ(m->id, n.id);
    EXPECT_EQ(m->pose.x(), n.pose.x());
    EXPECT_EQ(m->pose.y(), n.pose.y());
    EXPECT_EQ(m->pose.theta(), n.pose.theta());
  } else if (auto* r = std::get_if<RelabelEdit>(&a)) {
    const auto& s = std::get<RelabelEdit>(b);
    EXPECT_EQ(r->id, s.id);
    EXPECT_EQ(r->label, s.label);
    EXPECT_EQ(r->category, s.category);
    EXPECT_EQ(r->notes, s.notes);
  } else if (auto* d = std::get_if<RemoveNodeEdit>(&a)) {
    EXPECT_EQ(d->id, std::get<RemoveNodeEdit>(b).id);
  } else if (auto* g = std::get_if<MergeNodesEdit>(&a)) {
    EXPECT_EQ(g->kept, std::get<MergeNodesEdit>(b).kept);
    EXPECT_EQ(g->removed, std::get<MergeNodesEdit>(b).removed);
  } else {
    EXPECT_EQ(std::get<AddEdgeEdit>(a).from, std::get<AddEdgeEdit>(b).from);
    EXPECT_EQ(std::get<AddEdgeEdit>(a).to, std::get<AddEdgeEdit>(b).to);
  }
}

}  // namespace

TEST(TopologyEditJson, EveryKindRoundTrips) {
  const auto edits = sampleEdits();
  auto back = topologyEditsFromJson(topologyEditsToJson(edits), "history");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), edits.size());
  for (std::size_t i = 0; i < edits.size(); ++i) expectSame(edits[i], (*back)[i]);
  // One edit alone, as a session store keeps one per row.
  for (const auto& e : edits) {
    auto one = topologyEditFromJson(topologyEditToJson(e), "row");
    ASSERT_TRUE(one) << one.error().message;
    expectSame(e, *one);
  }
  auto empty = topologyEditsFromJson(topologyEditsToJson({}), "history");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());
}

TEST(TopologyEditJson, BadHistoriesAreReportedWithThePlace) {
  auto expectError = [](const std::string& text, const std::string& expected) {
    auto r = topologyEditsFromJson(text, "history");
    ASSERT_FALSE(r) << text;
    EXPECT_EQ(r.error().message.rfind("history: ", 0), 0u) << r.error().message;
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  };
  const std::string head = R"({"format": "cicerone-topology-edits", "version": 1, "edits": [)";
  expectError("{\"format\"", "not valid JSON");
  expectError(R"({"format": "cicerone-plan-edits", "version": 1, "edits": []})", "\"format\"");
  expectError(head + R"({"edit": "remove", "id": 1}, {"edit": "teleport", "id": 2}]})",
              "edits[1]: \"edit\" \"teleport\" is unknown");
  expectError(head + R"({"edit": "remove"}]})", "edits[0]: \"id\" must be an integer");
  expectError(head + R"({"edit": "merge", "kept": 1, "removed": -1}]})", "\"removed\" must be in");
  expectError(head + R"({"edit": "move", "id": 1, "pose": {"x": 0, "y": 0}}]})",
              "edits[0]: pose: \"theta\" must be a number");
  expectError(head + R"({"edit": "relabel", "id": 1, "label": "A", "category": "cave",
              "notes": ""}]})",
              "\"category\" \"cave\" is unknown");
  expectError(head + R"(7]})", "edits[0]: expected an object");
  auto one = topologyEditFromJson("[]", "row 12");
  ASSERT_FALSE(one);
  EXPECT_EQ(one.error().message, "row 12: expected an object");
}

TEST(TopologyEditJson, DamagedHistoriesNeverCrash) {
  int parsed = 0;
  test_support::forEachMutation(topologyEditsToJson(sampleEdits()), 3000, 5,
                                [&](const std::string& text) {
                                  Result<std::vector<TopologyEdit>> r = Error{""};
                                  EXPECT_NO_THROW(r = topologyEditsFromJson(text, "fuzz"));
                                  if (r) ++parsed;
                                });
  EXPECT_GT(parsed, 0);
}
