#include "core/export/assimp_export.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <memory>

#include "core/export/model_files.h"

namespace cicerone::exporting {
namespace {

aiVector3D toAi(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

aiMaterial* toAiMaterial(const SceneMaterial& m, const ExhibitScene& scene,
                         const std::string& model_path, bool texture_files) {
  auto* material = new aiMaterial;
  const aiString name(m.name);
  material->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor3D diffuse(m.color[0], m.color[1], m.color[2]);
  material->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
  const float opacity = m.color[3];
  material->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
  const int two_sided = m.double_sided ? 1 : 0;
  material->AddProperty(&two_sided, 1, AI_MATKEY_TWOSIDED);
  if (texture_files && m.texture >= 0 && m.texture < static_cast<int>(scene.textures.size())) {
    const aiString file(textureFileName(model_path, scene.textures[m.texture]));
    material->AddProperty(&file, AI_MATKEY_TEXTURE_DIFFUSE(0));
  }
  return material;
}

/// One node's mesh, moved to the node's place and turned to the file's axes.
aiMesh* toAiMesh(const SceneMesh& mesh, const Eigen::Vector3f& offset, const std::string& name,
                 UpAxis up) {
  auto* out = new aiMesh;
  out->mName = name;
  out->mMaterialIndex = static_cast<unsigned>(std::max(mesh.material, 0));
  out->mNumVertices = static_cast<unsigned>(mesh.positions.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned i = 0; i < out->mNumVertices; ++i)
    out->mVertices[i] = toAi(toAxes<float>(mesh.positions[i] + offset, up));
  if (mesh.normals.size() == mesh.positions.size()) {
    out->mNormals = new aiVector3D[out->mNumVertices];
    for (unsigned i = 0; i < out->mNumVertices; ++i)
      out->mNormals[i] = toAi(toAxes<float>(mesh.normals[i], up));
  }
  if (mesh.uvs.size() == mesh.positions.size()) {
    out->mTextureCoords[0] = new aiVector3D[out->mNumVertices];
    out->mNumUVComponents[0] = 2;
    for (unsigned i = 0; i < out->mNumVertices; ++i)
      out->mTextureCoords[0][i] = aiVector3D(mesh.uvs[i].x(), mesh.uvs[i].y(), 0.f);
  }
  const unsigned per_face = mesh.primitive == Primitive::Triangles ? 3
                            : mesh.primitive == Primitive::Lines   ? 2
                                                                   : 1;
  out->mPrimitiveTypes = per_face == 3   ? aiPrimitiveType_TRIANGLE
                         : per_face == 2 ? aiPrimitiveType_LINE
                                         : aiPrimitiveType_POINT;
  out->mNumFaces = static_cast<unsigned>(mesh.indices.size() / per_face);
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    out->mFaces[f].mNumIndices = per_face;
    out->mFaces[f].mIndices = new unsigned[per_face];
    for (unsigned k = 0; k < per_face; ++k)
      out->mFaces[f].mIndices[k] = mesh.indices[f * per_face + k];
  }
  return out;
}

}  // namespace

Status exportWithAssimp(const ExhibitScene& scene, const std::string& path,
                        const AssimpExportOptions& options) {
  // aiScene's destructor frees everything below it with delete / delete[], so every part is
  // allocated with new.
  auto out = std::make_unique<aiScene>();
  out->mRootNode = new aiNode(scene.root().name);

  out->mNumMaterials = static_cast<unsigned>(std::max<std::size_t>(scene.materials.size(), 1));
  out->mMaterials = new aiMaterial*[out->mNumMaterials];
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    out->mMaterials[i] = toAiMaterial(scene.materials[i], scene, path, options.texture_files);
  if (scene.materials.empty()) out->mMaterials[0] = new aiMaterial;

  std::vector<aiMesh*> meshes;
  std::vector<aiNode*> nodes;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& node = scene.nodes[i];
    if (node.mesh < 0 || node.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const SceneMesh& mesh = scene.meshes[node.mesh];
    if (mesh.indices.empty() || (options.triangles_only && mesh.primitive != Primitive::Triangles))
      continue;
    const Eigen::Vector3f offset = scene.worldTranslation(static_cast<int>(i)).cast<float>();
    meshes.push_back(toAiMesh(mesh, offset, node.name, options.up));
    auto* ai_node = new aiNode(node.name);
    ai_node->mParent = out->mRootNode;
    ai_node->mNumMeshes = 1;
    ai_node->mMeshes = new unsigned[1]{static_cast<unsigned>(meshes.size() - 1)};
    nodes.push_back(ai_node);
  }
  if (meshes.empty()) return Error{"cannot write " + path + ": the model has no geometry"};
  out->mNumMeshes = static_cast<unsigned>(meshes.size());
  out->mMeshes = new aiMesh*[meshes.size()];
  std::copy(meshes.begin(), meshes.end(), out->mMeshes);
  out->mRootNode->addChildren(static_cast<unsigned>(nodes.size()), nodes.data());

  Assimp::Exporter exporter;
  if (exporter.Export(out.get(), options.format_id, path) != AI_SUCCESS)
    return Error{"cannot write " + path + ": " + exporter.GetErrorString()};
  if (options.texture_files) return writeTextureFiles(scene, path);
  return Ok{};
}

}  // namespace cicerone::exporting
