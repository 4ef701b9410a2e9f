#include "core/export/exhibit_scene.h"

#include <algorithm>
#include <cctype>
#include <optional>

#include "core/export/occupancy_texture.h"

namespace cicerone::exporting {
namespace {

using Eigen::Vector2f;
using Eigen::Vector3f;

// Marker sizes: U-nodes float at about eye height so they read as "look here"; R-nodes sit on
// the floor as small waypoints.
constexpr float kUserMarkerRadius = 0.15f;
constexpr float kUserMarkerHeight = 1.6f;
constexpr float kRobotMarkerRadius = 0.08f;
constexpr float kTrajectoryHeight = 0.03f;   // just above the floor, so it is not hidden
constexpr double kTrajectoryMinStep = 0.05;  // m between kept trajectory points

/// A flat-shaded octahedron (8 faces, 3 own vertices each, so each face has its normal).
SceneMesh octahedron(const std::string& name, float radius, float centre_z, int material) {
  SceneMesh mesh;
  mesh.name = name;
  mesh.material = material;
  const Vector3f c(0, 0, centre_z);
  const Vector3f top = c + Vector3f(0, 0, radius), bottom = c - Vector3f(0, 0, radius);
  const Vector3f ring[4] = {c + Vector3f(radius, 0, 0), c + Vector3f(0, radius, 0),
                            c + Vector3f(-radius, 0, 0), c + Vector3f(0, -radius, 0)};
  auto face = [&](const Vector3f& p, const Vector3f& q, const Vector3f& r) {
    const Vector3f n = (q - p).cross(r - p).normalized();
    for (const Vector3f* v : {&p, &q, &r}) {
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
      mesh.positions.push_back(*v);
      mesh.normals.push_back(n);
    }
  };
  for (int i = 0; i < 4; ++i) {
    face(ring[i], ring[(i + 1) % 4], top);
    face(ring[(i + 1) % 4], ring[i], bottom);
  }
  return mesh;
}

/// A horizontal rectangle at height z, facing up or down, with UVs over its whole extent.
SceneMesh horizontalQuad(const std::string& name, const Eigen::Vector2d& lo,
                         const Eigen::Vector2d& hi, float z, bool facing_up, int material) {
  SceneMesh mesh;
  mesh.name = name;
  mesh.material = material;
  const Vector3f n(0, 0, facing_up ? 1.f : -1.f);
  const float x0 = static_cast<float>(lo.x()), y0 = static_cast<float>(lo.y());
  const float x1 = static_cast<float>(hi.x()), y1 = static_cast<float>(hi.y());
  mesh.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  mesh.normals.assign(4, n);
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = facing_up ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                           : std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2};
  return mesh;
}

/// A wall as one vertical quad from its end a to its end b, its normal to the left of a→b.
SceneMesh wallQuad(const modeling::Wall& wall, int material) {
  SceneMesh mesh;
  mesh.name = "wall_" + std::to_string(wall.id);
  mesh.material = material;
  const Vector3f a(static_cast<float>(wall.a.x()), static_cast<float>(wall.a.y()), 0.f);
  const Vector3f b(static_cast<float>(wall.b.x()), static_cast<float>(wall.b.y()), 0.f);
  const Vector3f up(0, 0, static_cast<float>(wall.height));
  const Vector3f d = (b - a).normalized();
  mesh.positions = {a, b, b + up, a + up};
  mesh.normals.assign(4, Vector3f(-d.y(), d.x(), 0.f));
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

int addMaterial(ExhibitScene& scene, const std::string& name, const Eigen::Vector4f& color,
                int texture = -1) {
  SceneMaterial m;
  m.name = name;
  m.color = color;
  m.texture = texture;
  scene.materials.push_back(m);
  return static_cast<int>(scene.materials.size()) - 1;
}

int addMesh(ExhibitScene& scene, SceneMesh mesh) {
  scene.meshes.push_back(std::move(mesh));
  return static_cast<int>(scene.meshes.size()) - 1;
}

int addNode(ExhibitScene& scene, int parent, SceneNode node) {
  scene.nodes.push_back(std::move(node));
  const int index = static_cast<int>(scene.nodes.size()) - 1;
  if (parent >= 0) scene.nodes[parent].children.push_back(index);
  return index;
}

int addGroup(ExhibitScene& scene, const std::string& name) {
  SceneNode group;
  group.name = name;
  return addNode(scene, 0, group);
}

/// The plan's walls' bounding box, if it has walls.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> planBounds(
    const modeling::FloorPlan& plan) {
  if (plan.walls.empty()) return std::nullopt;
  Eigen::Vector2d lo = plan.walls.front().a, hi = lo;
  for (const auto& w : plan.walls) {
    lo = lo.cwiseMin(w.a).cwiseMin(w.b);
    hi = hi.cwiseMax(w.a).cwiseMax(w.b);
  }
  return std::make_pair(lo, hi);
}

void addFloorAndCeiling(ExhibitScene& scene, const SessionResults& results,
                        const SceneOptions& options) {
  const auto bounds = planBounds(results.plan);
  if (options.floor) {
    const auto& map = results.occupancy;
    if (map && map->width > 0 && map->height > 0 && map->pixels) {
      SceneTexture texture = occupancyTexture(*map, options.max_texture_size);
      const Eigen::Vector2d lo = map->origin;
      const Eigen::Vector2d hi = lo + map->resolution * Eigen::Vector2d(map->width, map->height);
      scene.textures.push_back(std::move(texture));
      const int material = addMaterial(scene, "floor_occupancy_map", Eigen::Vector4f::Ones(),
                                       static_cast<int>(scene.textures.size()) - 1);
      SceneNode floor;
      floor.name = "floor";
      floor.mesh = addMesh(scene, horizontalQuad("floor", lo, hi, 0.f, true, material));
      addNode(scene, 0, floor);
    } else if (bounds) {
      const Eigen::Vector2d margin = Eigen::Vector2d::Constant(options.floor_margin);
      const int material = addMaterial(scene, "floor", {0.55f, 0.52f, 0.48f, 1.f});
      SceneNode floor;
      floor.name = "floor";
      floor.mesh = addMesh(scene, horizontalQuad("floor", bounds->first - margin,
                                                 bounds->second + margin, 0.f, true, material));
      addNode(scene, 0, floor);
    }
  }
  if (options.ceiling && bounds) {
    double top = 0.0;
    for (const auto& w : results.plan.walls) top = std::max(top, w.height);
    const int material = addMaterial(scene, "ceiling", {0.92f, 0.92f, 0.90f, 1.f});
    SceneNode ceiling;
    ceiling.name = "ceiling";
    ceiling.mesh = addMesh(scene, horizontalQuad("ceiling", bounds->first, bounds->second,
                                                 static_cast<float>(top), false, material));
    addNode(scene, 0, ceiling);
  }
}

void addWalls(ExhibitScene& scene, const modeling::FloorPlan& plan, const SceneOptions& options) {
  const int group = addGroup(scene, "walls");
  const int plain = addMaterial(scene, "wall", {0.86f, 0.84f, 0.79f, 1.f});
  for (const auto& wall : plan.walls) {
    if (wall.length() < 1e-6 || wall.height <= 0.0) continue;
    int material = plain;
    if (const auto it = options.wall_textures.find(wall.id);
        it != options.wall_textures.end() && !it->second.png.empty()) {
      scene.textures.push_back(
          {"wall_" + std::to_string(wall.id), it->second.png, it->second.width, it->second.height});
      material = addMaterial(scene, "wall_" + std::to_string(wall.id) + "_mosaic",
                             Eigen::Vector4f::Ones(), static_cast<int>(scene.textures.size()) - 1);
    }
    SceneNode node;
    node.name = "wall_" + std::to_string(wall.id);
    node.mesh = addMesh(scene, wallQuad(wall, material));
    node.extras = {{"cicerone_type", "wall"},
                   {"id", std::to_string(wall.id)},
                   {"height_m", std::to_string(wall.height)}};
    addNode(scene, group, node);
  }
}

void addTopology(ExhibitScene& scene, const topology::HybridMap& map, const SceneOptions& options) {
  int user_marker = -1, robot_marker = -1, user_group = -1, robot_group = -1;
  for (const auto& n : map.nodes()) {
    const bool user = n.type == topology::NodeType::User;
    if (!user && !options.robot_nodes) continue;
    SceneNode node;
    node.translation = {n.pose.x(), n.pose.y(), 0.0};
    if (user) {
      if (user_marker < 0) {
        const int material = addMaterial(scene, "user_node_marker", {0.95f, 0.45f, 0.1f, 1.f});
        user_marker = addMesh(
            scene, octahedron("user_node_marker", kUserMarkerRadius, kUserMarkerHeight, material));
        user_group = addGroup(scene, "user_nodes");
      }
      node.name = "node_" + std::to_string(n.id) + "_" + labelSlug(n.label);
      node.mesh = user_marker;
      node.extras = {{"cicerone_type", "user_node"},
                     {"id", std::to_string(n.id)},
                     {"label", n.label},
                     {"category", topology::nodeCategoryName(n.category)},
                     {"notes", n.notes}};
      addNode(scene, user_group, node);
    } else {
      if (robot_marker < 0) {
        const int material = addMaterial(scene, "robot_node_marker", {0.3f, 0.5f, 0.8f, 1.f});
        robot_marker = addMesh(scene, octahedron("robot_node_marker", kRobotMarkerRadius,
                                                 kRobotMarkerRadius, material));
        robot_group = addGroup(scene, "robot_nodes");
      }
      node.name = "robot_node_" + std::to_string(n.id);
      node.mesh = robot_marker;
      node.extras = {{"cicerone_type", "robot_node"}, {"id", std::to_string(n.id)}};
      addNode(scene, robot_group, node);
    }
  }
}

void addTrajectory(ExhibitScene& scene, const std::vector<TrajectoryPose>& trajectory) {
  SceneMesh mesh;
  mesh.name = "trajectory";
  std::optional<geometry::Pose2> last;
  for (const auto& p : trajectory) {
    if (last && last->distanceTo(p.pose) < kTrajectoryMinStep) continue;
    mesh.positions.emplace_back(static_cast<float>(p.pose.x()), static_cast<float>(p.pose.y()),
                                kTrajectoryHeight);
    last = p.pose;
  }
  if (mesh.positions.size() < 2) return;
  mesh.primitive = Primitive::Lines;
  for (std::uint32_t i = 0; i + 1 < mesh.positions.size(); ++i) {
    mesh.indices.push_back(i);
    mesh.indices.push_back(i + 1);
  }
  mesh.material = addMaterial(scene, "trajectory", {0.1f, 0.6f, 0.3f, 1.f});
  scene.materials.back().unlit = true;
  SceneNode node;
  node.name = "trajectory";
  node.mesh = addMesh(scene, std::move(mesh));
  node.extras = {{"cicerone_type", "trajectory"}};
  addNode(scene, 0, node);
}

}  // namespace

Eigen::Vector3d ExhibitScene::worldTranslation(int node) const {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = node; i >= 0; i = parentOf(i)) t += nodes[i].translation;
  return t;
}

int ExhibitScene::parentOf(int node) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int c : nodes[i].children)
      if (c == node) return static_cast<int>(i);
  return -1;
}

int ExhibitScene::findNode(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string labelSlug(const std::string& label) {
  std::string slug;
  bool gap = false;
  for (unsigned char c : label) {
    if (std::isalnum(c) && c < 128) {
      if (gap && !slug.empty()) slug += '_';
      slug += static_cast<char>(std::tolower(c));
      gap = false;
    } else {
      gap = true;
    }
    if (slug.size() >= 32) break;
  }
  return slug.empty() ? "node" : slug;
}

ExhibitScene buildExhibitScene(const SessionResults& results, const SceneOptions& options) {
  ExhibitScene scene;
  SceneNode root;
  root.name = "cicerone_model";
  root.extras = {{"cicerone_type", "model"}, {"title", results.title}, {"units", "m"}};
  scene.nodes.push_back(root);
  addWalls(scene, results.plan, options);
  addFloorAndCeiling(scene, results, options);
  addTopology(scene, results.topology, options);
  if (options.trajectory) addTrajectory(scene, results.trajectory);
  return scene;
}

}  // namespace cicerone::exporting
