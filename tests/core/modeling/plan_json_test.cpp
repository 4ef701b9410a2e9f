#include <gtest/gtest.h>

#include "core/modeling/plan_json.h"
#include "core/modeling/plan_svg.h"
#include "plan_fixtures.h"
#include "tests/support/text_mutations.h"

using namespace cicerone;
using namespace cicerone::modeling;

TEST(PlanJson, RoundTripKeepsWallsAndDerivesTheRest) {
  FloorPlan plan = fixtures::roomPlan();
  plan.walls[2].height = 4.25;
  const std::string text = floorPlanToJson(plan);
  auto back = floorPlanFromJson(text, "plan.json");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->walls.size(), plan.walls.size());
  for (std::size_t i = 0; i < plan.walls.size(); ++i) {
    EXPECT_EQ(back->walls[i].id, plan.walls[i].id);
    EXPECT_NEAR((back->walls[i].a - plan.walls[i].a).norm(), 0, 1e-4);
    EXPECT_NEAR((back->walls[i].b - plan.walls[i].b).norm(), 0, 1e-4);
    EXPECT_EQ(back->walls[i].height, plan.walls[i].height);
    EXPECT_EQ(back->walls[i].support, plan.walls[i].support);
  }
  EXPECT_EQ(back->corners.size(), plan.corners.size());
  EXPECT_EQ(back->openings.size(), plan.openings.size());
  EXPECT_NE(text.find("\"x1\""), std::string::npos);
  EXPECT_NE(text.find("\"corners\""), std::string::npos);
}

TEST(PlanJson, BadFilesAreReportedWithThePlace) {
  auto check = [](const std::string& text, const std::string& expected) {
    auto r = floorPlanFromJson(text, "p.json");
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  };
  check("{", "not valid JSON");
  check("[]", "expected an object");
  check(R"({"format": 3, "walls": []})", "\"format\"");
  check(R"({"format": "cicerone-floorplan"})", "\"walls\" must be an array");
  check(
      R"({"format": "cicerone-floorplan", "walls": [{"id": 1, "x1": 0, "y1": 0, "x2": "a", "y2": 0}]})",
      "walls[0]: \"x2\" must be a number");
  check(R"({"format": "cicerone-floorplan", "walls": [{"id": 1, "x1": 0, "y1": 0, "x2": 1, "y2": 0},
        {"id": 1, "x1": 0, "y1": 0, "x2": 1, "y2": 0}]})",
        "walls[1]: id 1 is used twice");
  check(
      R"({"format": "cicerone-floorplan", "walls": [{"id": 1, "x1": 0, "y1": 0, "x2": 1, "y2": 0, "height": -2}]})",
      "\"height\" must be positive");
  check(
      R"({"format": "cicerone-floorplan", "walls": [{"id": 1.5, "x1": 0, "y1": 0, "x2": 1, "y2": 0}]})",
      "\"id\" must be an integer");
}

// Fuzz-style: thousands of mutated documents (bytes flipped, dropped, duplicated, truncated)
// must each give a plan or an error, never a crash or an exception.
TEST(PlanJson, MutatedFilesNeverCrash) {
  int parsed = 0;
  test_support::forEachMutation(floorPlanToJson(fixtures::roomPlan()), 3000, 7,
                                [&](const std::string& text) {
                                  Result<FloorPlan> r = Error{""};
                                  EXPECT_NO_THROW(r = floorPlanFromJson(text, "fuzz")) << text;
                                  if (r) ++parsed;
                                });
  EXPECT_GT(parsed, 0);
}

TEST(PlanSvg, DrawsEveryWallAndAScaleBar) {
  const std::string svg = floorPlanToSvg(fixtures::roomPlan(), {.title = "room & door"});
  for (int id = 1; id <= 6; ++id)
    EXPECT_NE(svg.find("id=\"wall-" + std::to_string(id) + "\""), std::string::npos);
  EXPECT_NE(svg.find("1.00 m</text>"), std::string::npos) << "8 m wide with margins: a 1 m bar";
  EXPECT_NE(svg.find("room &amp; door"), std::string::npos);
  EXPECT_EQ(scaleBarLength(8.0), 1.0);
  EXPECT_EQ(scaleBarLength(30.0), 5.0);
  EXPECT_EQ(scaleBarLength(120.0), 20.0);
}
