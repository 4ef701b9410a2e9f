// The curator's plan edits as JSON, the session's undo history: each kind comes back as it was
// (so replaying the history gives the same plan), and a damaged history is an error that says
// where, never a crash.
#include <gtest/gtest.h>

#include "core/modeling/plan_edit_json.h"
#include "core/modeling/plan_json.h"
#include "plan_fixtures.h"
#include "tests/support/text_mutations.h"

using namespace cicerone;
using namespace cicerone::modeling;

namespace {

std::vector<PlanEdit> sampleEdits() {
  return {edit::MoveEndpoint{4, WallEnd::B, {0.1, 4.0 / 3.0}, false},
          edit::SplitWall{2, {4.5, 0.0}, kFirstEditId, kFirstEditId + 1},
          edit::MergeWalls{3, 6},
          edit::DeleteWall{kFirstEditId + 1},
          edit::AddWall{kFirstEditId + 2, {1.0, 1.0}, {2.0, 3.0}, 2.5},
          edit::SetHeight{1, 3.75}};
}

}  // namespace

TEST(PlanEditJson, EveryKindRoundTripsAndReplaysToTheSamePlan) {
  const auto edits = sampleEdits();
  const std::string text = planEditsToJson(edits);
  auto back = planEditsFromJson(text, "history");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), edits.size());
  for (std::size_t i = 0; i < edits.size(); ++i) {
    EXPECT_EQ((*back)[i].index(), edits[i].index());
    EXPECT_EQ(describe((*back)[i]), describe(edits[i]));
  }
  const auto& move = std::get<edit::MoveEndpoint>((*back)[0]);
  EXPECT_EQ(move.position.y(), 4.0 / 3.0) << "full precision";
  EXPECT_EQ(move.end, WallEnd::B);
  EXPECT_FALSE(move.with_connected);
  EXPECT_EQ(std::get<edit::AddWall>((*back)[4]).height, 2.5);
  // The same history over the same computed plan gives the same plan, bit for bit.
  const FloorPlan computed = fixtures::roomPlan();
  std::vector<SkippedEdit> skipped;
  const FloorPlan original = applyEdits(computed, edits, &skipped);
  EXPECT_TRUE(skipped.empty()) << skipped.front().reason;
  EXPECT_EQ(floorPlanToJson(applyEdits(computed, *back)), floorPlanToJson(original));

  for (const auto& e : edits) {
    auto one = planEditFromJson(planEditToJson(e), "row");
    ASSERT_TRUE(one) << one.error().message;
    EXPECT_EQ(describe(*one), describe(e));
  }
}

TEST(PlanEditJson, BadHistoriesAreReportedWithThePlace) {
  auto expectError = [](const std::string& text, const std::string& expected) {
    auto r = planEditsFromJson(text, "history");
    ASSERT_FALSE(r) << text;
    EXPECT_EQ(r.error().message.rfind("history: ", 0), 0u) << r.error().message;
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  };
  const std::string head = R"({"format": "cicerone-plan-edits", "version": 1, "edits": [)";
  expectError("", "not valid JSON");
  expectError(R"({"format": "cicerone-plan-edits", "version": 2, "edits": []})", "newer");
  expectError(head + R"({"edit": "delete", "wall": 1}, {"edit": "paint"}]})",
              "edits[1]: \"edit\" \"paint\" is unknown");
  expectError(head + R"({"edit": "move_endpoint", "wall": 1, "end": "c", "x": 0, "y": 0,
              "with_connected": true}]})",
              "edits[0]: \"end\" must be \"a\" or \"b\"");
  expectError(head + R"({"edit": "add", "id": 7, "x1": 0, "y1": 0, "x2": 1, "height": 3}]})",
              "edits[0]: \"y2\" must be a number");
  expectError(head + R"({"edit": "set_height", "wall": 0, "height": 3}]})", "\"wall\" must be in");
  expectError(head + R"({"edit": "split", "wall": 1, "x": 1e999, "y": 0}]})", "not valid JSON");
  expectError(R"({"format": "cicerone-plan-edits", "version": 1, "edits": {}})",
              "\"edits\" must be an array");
}

TEST(PlanEditJson, DamagedHistoriesNeverCrash) {
  int parsed = 0;
  test_support::forEachMutation(planEditsToJson(sampleEdits()), 3000, 3,
                                [&](const std::string& text) {
                                  Result<std::vector<PlanEdit>> r = Error{""};
                                  EXPECT_NO_THROW(r = planEditsFromJson(text, "fuzz"));
                                  if (r) ++parsed;
                                });
  EXPECT_GT(parsed, 0);
}
