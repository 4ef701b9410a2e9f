// The floor plan SVG for exhibitions, read back by an independent XML parser: one element per
// wall, the U-nodes' labels as text, door marks in the openings, a scale bar as long as the
// walls say, and a title block.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/export/export_2d.h"
#include "tests/core/export/xml_summary.h"
#include "tests/core/modeling/plan_fixtures.h"

using namespace cicerone;
using namespace cicerone::exporting;
using test_support::findElements;
using test_support::numberAttribute;

namespace {

topology::Node place(const std::string& label, double x, double y, topology::NodeType type) {
  topology::Node n;
  n.type = type;
  n.label = label;
  n.pose = geometry::Pose2(x, y, 0.0);
  return n;
}

/// The 6 m x 4 m room with a door, two U-nodes (one label needs escaping) and an R-node.
SessionResults museum() {
  SessionResults r;
  r.title = "Museo del Mulino & <Sala 1>";
  r.plan = modeling::fixtures::roomPlan();
  r.topology.addNode(place("Entrance", 2.5, 0.5, topology::NodeType::User));
  r.topology.addNode(place("R1", 3.0, 1.5, topology::NodeType::Robot));
  r.topology.addNode(place("The \"Mill\" & stones", 4.5, 3.0, topology::NodeType::User));
  return r;
}

std::string artifact(const std::string& name) {
  return (std::filesystem::path(CICERONE_ARTIFACTS_DIR) / name).string();
}

double length(const nlohmann::json& line) {
  return std::hypot(numberAttribute(line, "x2") - numberAttribute(line, "x1"),
                    numberAttribute(line, "y2") - numberAttribute(line, "y1"));
}

}  // namespace

TEST(ExportSvg, TheFloorPlanParsesAsXmlWithWallsLabelsScaleBarAndTitleBlock) {
  const SessionResults results = museum();
  const std::string path = artifact("export_plan.svg");
  ASSERT_TRUE(writeExport2d(results, Format2d::Svg, path, {.date = "2024-05-01"}));
  const nlohmann::json svg = test_support::readXml(path);
  ASSERT_FALSE(svg.is_discarded());
  EXPECT_EQ(svg["tag"], "svg");
  EXPECT_EQ(svg["namespace"], "http://www.w3.org/2000/svg");

  // One <line class="wall"> per wall, each named by its id.
  const auto walls = findElements(svg, "line", "wall");
  ASSERT_EQ(walls.size(), results.plan.walls.size());
  std::set<std::string> ids;
  for (const auto& w : walls) ids.insert(w["attrib"]["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"wall-1", "wall-2", "wall-3", "wall-4", "wall-5",
                                        "wall-6"}));

  // The U-nodes' labels, as typed; the R-node is not labelled.
  std::vector<std::string> labels;
  for (const auto& t : findElements(svg, "text", "mark-label")) labels.push_back(t["text"]);
  EXPECT_EQ(labels, (std::vector<std::string>{"Entrance", "The \"Mill\" & stones"}));
  EXPECT_EQ(findElements(svg, "circle", "place").size(), 2u);
  EXPECT_TRUE(findElements(svg, "circle", "waypoint").empty());

  // The scale bar: 8 m shown (6 m of walls and a metre each side) gives a 1 m bar, as long on
  // the page as a metre of wall: wall 2 runs 3 m from (3, 0) to (6, 0).
  const auto bars = findElements(svg, "line", "scale-bar");
  ASSERT_EQ(bars.size(), 1u);
  const auto wall2 = findElements(svg, [](const nlohmann::json& e) {
    return e["attrib"].value("id", std::string()) == "wall-2";
  });
  ASSERT_EQ(wall2.size(), 1u);
  EXPECT_NEAR(length(bars[0]), length(wall2[0]) / 3.0, 0.02);
  EXPECT_NEAR(length(bars[0]), 40.0, 0.02) << "40 px per metre by default";
  const auto bar_labels = findElements(svg, "text", "scale-label");
  ASSERT_EQ(bar_labels.size(), 1u);
  EXPECT_EQ(bar_labels[0]["text"], "1.00 m");

  // The opening between walls 1 and 2 is a gap with a door mark hinged at one end of the gap.
  const auto doors = findElements(svg, "path", "door");
  ASSERT_EQ(doors.size(), results.plan.openings.size());
  ASSERT_EQ(doors.size(), 1u);
  const std::string d = doors[0]["attrib"]["d"];
  auto moveTo = [](const nlohmann::json& wall, const char* x, const char* y) {
    char text[64];
    std::snprintf(text, sizeof text, "M %.2f %.2f ", numberAttribute(wall, x),
                  numberAttribute(wall, y));
    return std::string(text);
  };
  EXPECT_TRUE(d.rfind(moveTo(walls[0], "x2", "y2"), 0) == 0 ||
              d.rfind(moveTo(wall2[0], "x1", "y1"), 0) == 0)
      << d;
  EXPECT_NE(d.find(" A 40.00 40.00 "), std::string::npos) << "a 1 m swing: " << d;

  // The title block: the title as typed, the date, the print scale, the axes.
  const auto titles = findElements(svg, "text", "title");
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_EQ(titles[0]["text"], "Museo del Mulino & <Sala 1>");
  const auto block = findElements(svg, [](const nlohmann::json& e) {
    return e["tag"] == "g" && e["attrib"].value("id", std::string()) == "title-block";
  });
  ASSERT_EQ(block.size(), 1u);
  const std::string text = block[0]["text"];
  EXPECT_NE(text.find("2024-05-01"), std::string::npos) << text;
  EXPECT_NE(text.find("Scale 1:100"), std::string::npos) << text;
  EXPECT_NE(text.find("y up"), std::string::npos) << text;
  // Printed at 100 %, 1:100 is 10 mm per metre: the page is as wide in mm as the viewBox in
  // metres times ten.
  const std::string width = svg["attrib"]["width"];
  ASSERT_EQ(width.substr(width.size() - 2), "mm");
  const double view_width = std::stod(svg["attrib"]["viewBox"].get<std::string>().substr(4));
  EXPECT_NEAR(std::stod(width), view_width / 40.0 * 10.0, 0.02);
}

TEST(ExportSvg, WaypointsOnRequestAndAnEmptyPlanStillParses) {
  SessionResults results = museum();
  const std::string path = artifact("export_plan_waypoints.svg");
  ASSERT_TRUE(writeExport2d(results, Format2d::Svg, path, {.date = "x", .waypoints = true}));
  const nlohmann::json svg = test_support::readXml(path);
  ASSERT_FALSE(svg.is_discarded());
  EXPECT_EQ(findElements(svg, "circle", "waypoint").size(), 1u);
  EXPECT_EQ(findElements(svg, "text", "mark-label").size(), 2u) << "waypoints have no labels";

  // A session with no walls and no nodes yet (and a control character in its title).
  SessionResults empty;
  empty.title = std::string("New\x01 session");
  const std::string empty_path = artifact("export_plan_empty.svg");
  ASSERT_TRUE(writeExport2d(empty, Format2d::Svg, empty_path));
  const nlohmann::json empty_svg = test_support::readXml(empty_path);
  ASSERT_FALSE(empty_svg.is_discarded());
  EXPECT_TRUE(findElements(empty_svg, "line", "wall").empty());
  EXPECT_EQ(findElements(empty_svg, "text", "title")[0]["text"], "New session");
}

TEST(ExportSvg, AnUnwritablePathIsAnErrorNamingIt) {
  auto s = writeExport2d(museum(), Format2d::Svg, "/nonexistent-dir/plan.svg");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("/nonexistent-dir/plan.svg"), std::string::npos);
}
