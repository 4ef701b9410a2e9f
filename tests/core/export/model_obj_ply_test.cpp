#include <gtest/gtest.h>

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <filesystem>

#include "core/export/model_export.h"
#include "core/export/occupancy_texture.h"
#include "model_fixtures.h"

using namespace cicerone::exporting;

namespace {

unsigned vertexCount(const aiScene* scene) {
  unsigned n = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) n += scene->mMeshes[i]->mNumVertices;
  return n;
}

bool anyVertexNear(const aiScene* scene, const aiVector3D& p) {
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned i = 0; i < scene->mMeshes[m]->mNumVertices; ++i)
      if ((scene->mMeshes[m]->mVertices[i] - p).Length() < 1e-4f) return true;
  return false;
}

}  // namespace

TEST(ModelObj, AssimpReimportsMeshesAndTheFloorTexture) {
  const std::string dir = fixtures::scratchDir("obj");
  const std::string path = dir + "/room.obj";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::Obj, path);
  ASSERT_TRUE(status) << status.error().message;
  EXPECT_TRUE(std::filesystem::exists(dir + "/room.mtl"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/room_floor.png"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // One mesh per placed node: 5 walls, the floor, 2 U-node and 1 R-node markers, the trajectory.
  EXPECT_EQ(scene->mNumMeshes, static_cast<unsigned>(fixtures::kWalls + 5));
  // OBJ gives every face corner a vertex of its own: 6 per wall and floor, 24 per marker, 2 per
  // trajectory segment.
  EXPECT_EQ(vertexCount(scene),
            6u * fixtures::kWalls + 6 + 3 * 24 + 2 * (fixtures::kTrajectoryPoints - 1));
  unsigned textured = 0;
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    aiString file;
    if (scene->mMaterials[i]->GetTexture(aiTextureType_DIFFUSE, 0, &file) == AI_SUCCESS) {
      EXPECT_STREQ(file.C_Str(), "room_floor.png");
      ++textured;
    }
  }
  EXPECT_EQ(textured, 1u);
  for (const char* name : {"wall_1", "wall_5", "floor", "node_1_entrance", "robot_node_2"})
    EXPECT_NE(scene->mRootNode->FindNode(name), nullptr) << name;
  EXPECT_TRUE(anyVertexNear(scene, {4.f, 2.5f, -3.f}));  // y up: map (4, 3, 2.5)
}

TEST(ModelPly, AssimpReimportsTheMeshZUp) {
  const std::string path = fixtures::scratchDir("ply") + "/room.ply";
  const auto status = writeModel(fixtures::smallRoom(), ModelFormat::Ply, path);
  ASSERT_TRUE(status) << status.error().message;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // PLY holds one mesh: the triangles of the walls, the floor and the 3 markers (no lines).
  EXPECT_EQ(scene->mNumMeshes, 1u);
  EXPECT_EQ(vertexCount(scene), 4u * fixtures::kWalls + 4 + 3 * 24);
  EXPECT_EQ(scene->mMeshes[0]->mNumFaces, 2u * fixtures::kWalls + 2 + 3 * 8);
  EXPECT_TRUE(anyVertexNear(scene, {4.f, 3.f, 2.5f}));  // z up: map (4, 3, 2.5) as it is
}

TEST(ModelPly, PointCloudHasOneVertexPerOccupiedCell) {
  const SessionResults room = fixtures::smallRoom();
  std::size_t occupied = 0;
  for (std::uint8_t v : *room.occupancy->pixels) occupied += v == 0;
  ASSERT_GT(occupied, 500u);
  const std::string path = fixtures::scratchDir("ply_points") + "/room_points.ply";
  const auto status = writeModel(room, ModelFormat::PlyPointCloud, path);
  ASSERT_TRUE(status) << status.error().message;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 1u);
  EXPECT_EQ(scene->mMeshes[0]->mNumVertices, occupied);
  EXPECT_TRUE(scene->mMeshes[0]->mPrimitiveTypes & aiPrimitiveType_POINT);
  // The cell at column 10, row 5 (wall 1) has its centre at (0.275, 0.025).
  EXPECT_TRUE(anyVertexNear(scene, {0.275f, 0.025f, 0.f}));
}

TEST(ModelPly, PointCloudWithoutAMapSamplesTheWalls) {
  SessionResults room = fixtures::smallRoom();
  room.occupancy.reset();
  const std::string path = fixtures::scratchDir("ply_plan_points") + "/plan_points.ply";
  ModelOptions options;
  options.point_spacing = 0.5;
  ASSERT_TRUE(writeModel(room, ModelFormat::PlyPointCloud, path, options));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // Walls of 1.5, 1.5, 3, 4, 3 m: 4, 4, 7, 9, 7 points along, 6 up (2.5 m / 0.5 m + 1).
  EXPECT_EQ(scene->mMeshes[0]->mNumVertices, (4u + 4 + 7 + 9 + 7) * 6);
}
