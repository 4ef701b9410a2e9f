#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/export/model_export.h"
#include "model_fixtures.h"
#include "run_command.h"

using namespace cicerone::exporting;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// One Shape per placed node: 5 walls, the floor, 2 U-node and 1 R-node markers, the trajectory.
constexpr int kShapes = fixtures::kWalls + 5;

TEST(ModelX3d, ParsesAsXmlWithShapesNamesAndLabels) {
  const std::string dir = fixtures::scratchDir("x3d");
  const std::string path = dir + "/room.x3d";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::X3d, path);
  ASSERT_TRUE(status) << status.error().message;
  EXPECT_TRUE(std::filesystem::exists(dir + "/room_floor.png"));
  const auto result =
      fixtures::runCommand("python3 " CICERONE_SOURCE_DIR "/tests/tools/check_x3d.py " + path);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("shapes=" + std::to_string(kShapes) + "\n"), std::string::npos)
      << result.output;
  for (const char* name : {"cicerone_model", "wall_1", "wall_5", "floor", "node_1_entrance",
                           "node_3_fresco_of_the_annunciation", "robot_node_2", "trajectory"})
    EXPECT_NE(result.output.find(name), std::string::npos) << name;
  // MFString values, quoted; XML escapes undone by the parser.
  EXPECT_NE(result.output.find("labels=\"Entrance\"|\"Fresco of the Annunciation\""),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("textures=\"room_floor.png\""), std::string::npos) << result.output;
}

TEST(ModelVrml, IsVrml97WithNamesAndYUpCoordinates) {
  const std::string path = fixtures::scratchDir("wrl") + "/room.wrl";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::Vrml, path);
  ASSERT_TRUE(status) << status.error().message;
  const std::string text = readText(path);
  EXPECT_EQ(text.rfind("#VRML V2.0 utf8\n", 0), 0u);
  for (const char* def :
       {"DEF wall_4 Transform", "DEF node_1_entrance Transform", "DEF trajectory Transform"})
    EXPECT_NE(text.find(def), std::string::npos) << def;
  EXPECT_NE(text.find("Fresco of the Annunciation (exhibit)"), std::string::npos);
  // VTK's reader rejects \" in strings, so the notes' double quotes become single ones.
  EXPECT_NE(text.find("Tempera & gold leaf, 'restored' <1998>"), std::string::npos);
  // Wall 4's top corner above map (4, 3) at 2.5 m is (4, 2.5, -3) in VRML's y-up axes.
  const std::string wall = text.substr(text.find("DEF wall_4 Transform"), 800);
  EXPECT_NE(wall.find("4 2.5 -3"), std::string::npos) << wall;
  std::size_t shapes = 0;
  for (std::size_t p = text.find("Shape {"); p != std::string::npos;
       p = text.find("Shape {", p + 1))
    ++shapes;
  EXPECT_EQ(shapes, static_cast<std::size_t>(kShapes));
}
