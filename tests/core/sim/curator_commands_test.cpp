#include <gtest/gtest.h>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

std::string errorOf(const std::string& text) {
  const auto r = parseWorld(text, "test.json");
  return r.ok() ? std::string("(no error)") : r.error().message;
}

}  // namespace

TEST(CuratorCommands, ParsedFromATourWaypoint) {
  const auto r = parseWorld(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
      "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0],
      "tours": [{"name": "t", "waypoints": [
        {"at": [2, 1], "pause": 4, "commands": [
          {"do": "node_here", "label": "The Mill", "category": "exhibit", "notes": "north"},
          {"do": "node_there", "label": "Door", "category": "door", "delay": 3}]},
        {"at": [3, 1], "commands": [{"do": "quit"}]}]}]})",
                            "test.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& wps = r.value().tours.front().waypoints;
  ASSERT_EQ(wps[0].commands.size(), 2u);
  EXPECT_EQ(wps[0].commands[0].kind, CuratorCommand::Kind::NodeHere);
  EXPECT_EQ(wps[0].commands[0].label, "The Mill");
  EXPECT_EQ(wps[0].commands[0].category, "exhibit");
  EXPECT_EQ(wps[0].commands[0].notes, "north");
  EXPECT_DOUBLE_EQ(wps[0].commands[0].delay, 1.5);
  EXPECT_EQ(wps[0].commands[1].kind, CuratorCommand::Kind::NodeThere);
  EXPECT_DOUBLE_EQ(wps[0].commands[1].delay, 3.0);
  ASSERT_EQ(wps[1].commands.size(), 1u);
  EXPECT_EQ(wps[1].commands[0].kind, CuratorCommand::Kind::Quit);
}

TEST(CuratorCommands, BadCommandsNameTheirPlace) {
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
      "tours": [{"name": "t", "waypoints": [{"at": [1, 1], "commands": [{"do": "dance"}]}]}],
      "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: tours[0]: waypoints[0]: commands[0]: \"do\" must be follow, node_here, "
            "node_there or quit, not \"dance\"");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
      "tours": [{"name": "t", "waypoints": [{"at": [1, 1], "commands": {"do": "quit"}}]}],
      "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: tours[0]: waypoints[0]: \"commands\" must be an array");
  EXPECT_NE(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
      "tours": [{"name": "t", "waypoints": [{"at": [1, 1], "commands": [{"do": "quit", "delay": -1}]}]}],
      "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "(no error)");
}

TEST(CuratorCommands, SaidOnceEachAfterHerArrivalAndDelay) {
  World w = handBuiltWorld({straightWall("w", {30, -10}, {30, 10})}, {}, {1.0, 3.0});
  Walk tour;
  tour.name = "two stops";
  CuratorCommand here{CuratorCommand::Kind::NodeHere, "first", "exhibit", "", 1.0};
  CuratorCommand quit{CuratorCommand::Kind::Quit, "", "other", "", 0.0};
  tour.waypoints = {{{3.0, 3.0}, 1.0, 4.0, {here}}, {{6.0, 3.0}, 1.0, 0.0, {quit}}};
  w.tours.push_back(tour);
  Simulator sim(w, exactOptions());
  // She walks 2 m at up to 1 m/s (accelerating and slowing), so she arrives after 2-4 s.
  std::vector<std::pair<double, CuratorCommand>> heard;
  while (sim.time() < 20.0) {
    runFor(sim, 0.05);
    for (const auto& c : sim.takeCuratorCommands()) heard.emplace_back(sim.time(), c);
  }
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[0].second.label, "first");
  EXPECT_GT(heard[0].first, 3.0);
  EXPECT_LT(heard[0].first, 5.5);
  EXPECT_EQ(heard[1].second.kind, CuratorCommand::Kind::Quit);
  // The quit comes at the second waypoint: after her 4 s pause and 3 m more.
  EXPECT_GT(heard[1].first, heard[0].first + 4.0 + 2.0);
  EXPECT_TRUE(sim.tourFinished());
}
