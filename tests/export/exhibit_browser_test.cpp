#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../core/export/model_fixtures.h"
#include "../core/export/run_command.h"
#include "core/export/exhibit_package.h"
#include "core/modeling/plan_svg.h"

using namespace cicerone::exporting;
namespace fs = std::filesystem;

namespace {

constexpr const char* kChromium = "/usr/bin/chromium";

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string writeRoomPackage(const std::string& name) {
  const std::string dir = fixtures::scratchDir(name);
  const SessionResults room = fixtures::smallRoom();
  ExhibitOptions options;
  options.plan_svg = cicerone::modeling::floorPlanToSvg(room.plan, {.title = room.title});
  const auto status = writeExhibitPackage(room, dir, options);
  EXPECT_TRUE(status) << status.error().message;
  return dir;
}

}  // namespace

TEST(ExhibitPackage, HoldsEverythingItNeedsOffline) {
  const fs::path dir = writeRoomPackage("exhibit_files");
  for (const char* file : {"index.html", "model.glb", "model.js", "viewer.js", "plan.svg",
                           "README.txt", "LICENSE-three.txt"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  const std::string html = readText(dir / "index.html");
  EXPECT_NE(html.find("<title>Sala degli Affreschi</title>"), std::string::npos);
  EXPECT_NE(html.find("<script src=\"model.js\"></script>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"plan.svg\""), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "index.html must not reach the network";
  EXPECT_EQ(html.find("type=\"module\""), std::string::npos) << "file:// pages cannot load modules";
  // The embedded model is the GLB byte for byte.
  const std::string js = readText(dir / "model.js");
  std::ifstream glb(dir / "model.glb", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(glb)), {});
  EXPECT_NE(js.find("\"" + base64(bytes) + "\""), std::string::npos);
  EXPECT_NE(readText(dir / "README.txt").find("Double-click index.html"), std::string::npos);
}

// Opens the package from disk in headless Chromium: the model loads (WebGL on SwiftShader), the
// U-nodes' labels are hotspots, a click shows the place's details, nothing goes to the network.
TEST(ExhibitPackage, OpensFromDiskInHeadlessChromium) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " is not installed (setup.sh installs Debian's chromium)";
  const std::string dir = writeRoomPackage("exhibit_browser");
  const std::string screenshot = std::string(CICERONE_ARTIFACTS_DIR) + "/exhibit_package.png";
  fs::remove(screenshot);
  const auto result =
      fixtures::runCommand(std::string("node ") + CICERONE_TEST_TOOLS_DIR + "/exhibit_check.mjs " +
                           dir + " " + screenshot + " " + kChromium);
  std::cout << result.output;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // 14 glTF nodes: the root, 3 groups, 5 walls, the floor, 2 U-nodes, 1 R-node, the trajectory.
  EXPECT_NE(result.output.find("loaded=true nodes=14 hotspots=2 info=Entrance network=0"),
            std::string::npos);
  EXPECT_NE(result.output.find("labels=Entrance|Fresco of the Annunciation\n"), std::string::npos);
  ASSERT_TRUE(fs::exists(screenshot));
  EXPECT_GT(fs::file_size(screenshot), 20'000u);  // a picture, not a blank page
}
