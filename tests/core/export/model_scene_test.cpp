#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/export/exhibit_scene.h"
#include "core/export/occupancy_texture.h"
#include "core/slam/map_pixel.h"
#include "model_fixtures.h"

using namespace cicerone::exporting;

TEST(ExhibitScene, NamesWallsNodesAndGroups) {
  const ExhibitScene scene = buildExhibitScene(fixtures::smallRoom());
  EXPECT_EQ(scene.root().name, "cicerone_model");
  for (int id = 1; id <= fixtures::kWalls; ++id)
    EXPECT_GE(scene.findNode("wall_" + std::to_string(id)), 0) << id;
  for (const char* name :
       {"walls", "floor", "user_nodes", "node_1_entrance", "node_3_fresco_of_the_annunciation",
        "robot_nodes", "robot_node_2", "trajectory"})
    EXPECT_GE(scene.findNode(name), 0) << name;
  EXPECT_LT(scene.findNode("ceiling"), 0);  // off by default
  const SceneNode& fresco = scene.nodes[scene.findNode("node_3_fresco_of_the_annunciation")];
  EXPECT_EQ(fresco.translation, Eigen::Vector3d(1.0, 2.5, 0.0));
  const auto has = [&](const std::string& key, const std::string& value) {
    for (const auto& [k, v] : fresco.extras)
      if (k == key) return v == value;
    return false;
  };
  EXPECT_TRUE(has("label", "Fresco of the Annunciation"));
  EXPECT_TRUE(has("category", "exhibit"));
  EXPECT_TRUE(has("notes", "Tempera & gold leaf, \"restored\" <1998>"));
}

TEST(ExhibitScene, WallIsADoubleSidedQuadOfItsHeight) {
  const ExhibitScene scene = buildExhibitScene(fixtures::smallRoom());
  const SceneMesh& wall = scene.meshes[scene.nodes[scene.findNode("wall_3")].mesh];
  ASSERT_EQ(wall.positions.size(), 4u);
  EXPECT_EQ(wall.indices.size(), 6u);
  EXPECT_EQ(wall.normals.size(), 4u);
  EXPECT_EQ(wall.uvs.size(), 4u);
  // Wall 3 runs from (4, 0) north to (4, 3): its normal points west, into the room.
  EXPECT_TRUE(wall.normals[0].isApprox(Eigen::Vector3f(-1, 0, 0)));
  EXPECT_TRUE(wall.positions[2].isApprox(Eigen::Vector3f(4, 3, 2.5)));
  EXPECT_TRUE(scene.materials[wall.material].double_sided);
  EXPECT_LT(scene.materials[wall.material].texture, 0);  // no mosaic yet: plain
}

TEST(ExhibitScene, FloorCarriesTheOccupancyMapAndWallTexturesPlugIn) {
  SceneOptions options;
  options.ceiling = true;
  options.wall_textures[4] = {{0x89, 'P', 'N', 'G'}, 1, 1};  // bytes only, not decoded here
  const ExhibitScene scene = buildExhibitScene(fixtures::smallRoom(), options);
  const SceneMesh& floor = scene.meshes[scene.nodes[scene.findNode("floor")].mesh];
  const SceneMaterial& material = scene.materials[floor.material];
  ASSERT_GE(material.texture, 0);
  const SceneTexture& texture = scene.textures[material.texture];
  EXPECT_EQ(texture.width, 90);
  EXPECT_EQ(texture.height, 70);
  // The picture is the map seen from above: its first row is the north (largest y).
  const cv::Mat picture = cv::imdecode(texture.png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(picture.type(), CV_8UC1);
  EXPECT_EQ(picture.at<std::uint8_t>(69 - 64, 45), 0);      // north wall 4, y = 2.975
  EXPECT_EQ(picture.at<std::uint8_t>(69 - 5, 10), 0);       // south wall 1, y = 0.025
  EXPECT_EQ(picture.at<std::uint8_t>(69 - 5, 40), 254);     // the door, free
  EXPECT_EQ(picture.at<std::uint8_t>(0, 0), cicerone::slam::kRosUnknownPixel);  // outside: never seen
  EXPECT_TRUE(floor.positions[0].isApprox(Eigen::Vector3f(-0.25f, -0.25f, 0)));
  EXPECT_TRUE(floor.positions[2].isApprox(Eigen::Vector3f(4.25f, 3.25f, 0)));
  const SceneMesh& wall4 = scene.meshes[scene.nodes[scene.findNode("wall_4")].mesh];
  EXPECT_EQ(scene.textures[scene.materials[wall4.material].texture].name, "wall_4");
  const SceneMesh& ceiling = scene.meshes[scene.nodes[scene.findNode("ceiling")].mesh];
  EXPECT_FLOAT_EQ(ceiling.positions[0].z(), 2.5f);
  EXPECT_FLOAT_EQ(ceiling.normals[0].z(), -1.f);
}

TEST(ExhibitScene, OptionalPartsCanBeLeftOut) {
  SceneOptions options;
  options.robot_nodes = false;
  options.trajectory = false;
  options.floor = false;
  const ExhibitScene scene = buildExhibitScene(fixtures::smallRoom(), options);
  for (const char* name : {"robot_nodes", "robot_node_2", "trajectory", "floor"})
    EXPECT_LT(scene.findNode(name), 0) << name;
  EXPECT_GE(scene.findNode("node_1_entrance"), 0);
}

TEST(ExhibitScene, LabelSlugs) {
  EXPECT_EQ(labelSlug("Fresco of the Annunciation"), "fresco_of_the_annunciation");
  EXPECT_EQ(labelSlug("  Sala #2 (nord) "), "sala_2_nord");
  EXPECT_EQ(labelSlug("Caffè"), "caff");
  EXPECT_EQ(labelSlug("***"), "node");
  EXPECT_EQ(labelSlug(std::string(50, 'a')).size(), 32u);
}
