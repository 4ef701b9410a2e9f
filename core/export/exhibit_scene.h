#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/export/session_results.h"

namespace cicerone::exporting {

/// A PNG image held in memory, ready to embed or to write beside a model.
struct SceneTexture {
  std::string name;               ///< file stem when written beside a model, e.g. "floor"
  std::vector<std::uint8_t> png;  ///< the encoded file
  int width = 0;
  int height = 0;
};

struct SceneMaterial {
  std::string name;
  Eigen::Vector4f color = Eigen::Vector4f::Ones();  ///< linear RGBA, multiplied with the texture
  int texture = -1;                                 ///< index into ExhibitScene::textures
  bool double_sided = true;  ///< walls are single quads seen from both rooms they divide
  bool unlit = false;        ///< lines and points: no normals, so no shading
};

enum class Primitive { Triangles, Lines, Points };

/// Geometry in its node's frame. UVs follow OpenGL's convention (v = 0 at the image's bottom
/// row); writers whose format counts v from the top flip it.
struct SceneMesh {
  std::string name;
  Primitive primitive = Primitive::Triangles;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< empty or one per position
  std::vector<Eigen::Vector2f> uvs;      ///< empty or one per position
  std::vector<std::uint32_t> indices;    ///< 3 per triangle, 2 per line, 1 per point
  int material = 0;
};

/// A named place in the model's tree; extras become glTF `extras` (and metadata elsewhere).
struct SceneNode {
  std::string name;
  int mesh = -1;  ///< -1: a group or an empty place
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  std::vector<std::pair<std::string, std::string>> extras;
  std::vector<int> children;
};

/// A writer-neutral 3D model of a session, in the map frame (x east, y north, z up, metres).
/// Each writer converts to its format's axes, so every format sees the same model.
struct ExhibitScene {
  std::vector<SceneNode> nodes;  ///< nodes[0] is the root
  std::vector<SceneMesh> meshes;
  std::vector<SceneMaterial> materials;
  std::vector<SceneTexture> textures;

  const SceneNode& root() const { return nodes.front(); }
  /// The node's translation plus its ancestors' (the tree has translations only).
  Eigen::Vector3d worldTranslation(int node) const;
  int parentOf(int node) const;                 ///< -1 for the root
  int findNode(const std::string& name) const;  ///< -1 if absent
};

/// A picture for one wall, laid over its quad: u runs from end a (0) to end b (1), v from the
/// floor (0) to the top (1). This is where the camera mosaics of issue #7 plug in.
struct WallTexture {
  std::vector<std::uint8_t> png;
  int width = 0;
  int height = 0;
};

struct SceneOptions {
  bool floor = true;     ///< textured with the occupancy map where there is one
  bool ceiling = false;  ///< hides the rooms from above, so off for an overview
  bool robot_nodes = true;
  bool trajectory = true;
  std::map<int, WallTexture> wall_textures;  ///< by wall id; walls without one are plain
  /// The floor texture's longest side at most (WebGL's safe minimum of 4096 texels).
  int max_texture_size = 4096;
  double floor_margin = 0.5;  ///< m around the walls when the floor follows the plan
};

/// A label as it goes into node names: lower case ASCII letters and digits,
/// other runs of characters as one '_', at most 32 characters ("node" if nothing is left).
std::string labelSlug(const std::string& label);

/// The model: walls `wall_<id>` (group "walls"), "floor", "ceiling", U-nodes
/// `node_<id>_<slug>` (group "user_nodes", extras: type, id, label, category, notes),
/// R-nodes `robot_node_<id>` (group "robot_nodes") and the "trajectory" as a line strip.
ExhibitScene buildExhibitScene(const SessionResults& results, const SceneOptions& options = {});

}  // namespace cicerone::exporting
