#include <gtest/gtest.h>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <fstream>

#include "core/export/model_export.h"
#include "model_fixtures.h"
#include "run_command.h"

using namespace cicerone::exporting;

namespace {

std::string writeRoomGlb(const std::string& name) {
  const std::string path = fixtures::scratchDir(name) + "/room.glb";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::Glb, path);
  EXPECT_TRUE(status) << status.error().message;
  return path;
}

const aiMesh* meshNamed(const aiScene* scene, const std::string& name) {
  for (unsigned i = 0; i < scene->mNumMeshes; ++i)
    if (scene->mMeshes[i]->mName.C_Str() == name) return scene->mMeshes[i];
  return nullptr;
}

bool hasVertexNear(const aiMesh* mesh, const aiVector3D& p) {
  for (unsigned i = 0; i < mesh->mNumVertices; ++i)
    if ((mesh->mVertices[i] - p).Length() < 1e-5f) return true;
  return false;
}

}  // namespace

// glTF meshes: 5 walls, the floor, one marker shared by the U-nodes, one by the R-nodes, the
// trajectory. Vertices: 4 per wall, 4 for the floor, 24 per marker (flat octahedron), 23 points.
constexpr unsigned kGlbMeshes = fixtures::kWalls + 4;
constexpr unsigned kGlbVertices = 4 * fixtures::kWalls + 4 + 24 + 24 + fixtures::kTrajectoryPoints;

TEST(ModelGlb, AssimpReimportsMeshesTextureAndNamedNodes) {
  const std::string path = writeRoomGlb("glb_assimp");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  EXPECT_EQ(scene->mNumMeshes, kGlbMeshes);
  unsigned vertices = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) vertices += scene->mMeshes[i]->mNumVertices;
  EXPECT_EQ(vertices, kGlbVertices);
  ASSERT_EQ(scene->mNumTextures, 1u);  // the occupancy map, embedded
  EXPECT_STREQ(scene->mTextures[0]->achFormatHint, "png");
  for (const char* name :
       {"cicerone_model", "wall_1", "wall_2", "wall_3", "wall_4", "wall_5", "floor",
        "node_1_entrance", "node_3_fresco_of_the_annunciation", "robot_node_2", "trajectory"})
    EXPECT_NE(scene->mRootNode->FindNode(name), nullptr) << name;
  const aiNode* fresco = scene->mRootNode->FindNode("node_3_fresco_of_the_annunciation");
  ASSERT_NE(fresco, nullptr);
  ASSERT_NE(fresco->mMetaData, nullptr);  // assimp reads glTF extras as node metadata
  aiString label;
  ASSERT_TRUE(fresco->mMetaData->Get("label", label));
  EXPECT_STREQ(label.C_Str(), "Fresco of the Annunciation");
}

TEST(ModelGlb, CoordinatesAreYUpMetres) {
  const std::string path = writeRoomGlb("glb_axes");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // Wall 4 runs from (4, 3) to (0, 3), 2.5 m high: its top corner above (4, 3) is map
  // (4, 3, 2.5), which is glTF (x, z, -y) = (4, 2.5, -3).
  const aiMesh* wall = meshNamed(scene, "wall_4");
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(hasVertexNear(wall, {4.f, 2.5f, -3.f}));
  EXPECT_TRUE(hasVertexNear(wall, {0.f, 0.f, -3.f}));
  // The U-node at map (1, 2.5) is placed by its node's translation.
  const aiNode* fresco = scene->mRootNode->FindNode("node_3_fresco_of_the_annunciation");
  ASSERT_NE(fresco, nullptr);
  EXPECT_NEAR(fresco->mTransformation.a4, 1.0, 1e-6);
  EXPECT_NEAR(fresco->mTransformation.b4, 0.0, 1e-6);
  EXPECT_NEAR(fresco->mTransformation.c4, -2.5, 1e-6);
}

TEST(ModelGlb, KhronosValidatorReportsNoErrors) {
  const std::string path = writeRoomGlb("glb_validator");
  const auto result =
      fixtures::runCommand("node " CICERONE_TEST_TOOLS_DIR "/validate_gltf.mjs " + path);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("errors=0 "), std::string::npos) << result.output;
  // Warnings are not failures for the validator, but the writer aims for none.
  EXPECT_NE(result.output.find("warnings=0 "), std::string::npos) << result.output;
  std::cout << result.output.substr(0, result.output.find('\n')) << '\n';
}

TEST(ModelGlb, FileStartsWithTheGlbHeader) {
  const std::string path = writeRoomGlb("glb_header");
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  std::uint32_t version = 0, length = 0;
  in.read(magic, 4);
  in.read(reinterpret_cast<char*>(&version), 4);
  in.read(reinterpret_cast<char*>(&length), 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  EXPECT_EQ(version, 2u);
  in.seekg(0, std::ios::end);
  EXPECT_EQ(static_cast<std::uint32_t>(in.tellg()), length);
  EXPECT_EQ(length % 4, 0u);
}
