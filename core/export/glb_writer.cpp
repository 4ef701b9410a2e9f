#include "core/export/glb_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/export/model_axes.h"
#include "core/export/model_files.h"

namespace cicerone::exporting {
namespace {

using json = nlohmann::json;

// glTF 2.0 enumerations (the spec's numbers, from WebGL).
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071;
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

int primitiveMode(Primitive p) {
  switch (p) {
    case Primitive::Points:
      return 0;
    case Primitive::Lines:
      return 1;
    case Primitive::Triangles:
      break;
  }
  return 4;
}

/// The one binary buffer and the views and accessors into it.
class BufferBuilder {
 public:
  explicit BufferBuilder(json& doc) : doc_(doc) {}

  int view(const void* data, std::size_t bytes, int target) {
    align();
    json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bin_.insert(bin_.end(), p, p + bytes);
    doc_["bufferViews"].push_back(v);
    return static_cast<int>(doc_["bufferViews"].size()) - 1;
  }

  template <int N>
  int floats(const std::vector<Eigen::Matrix<float, N, 1>>& values, bool with_bounds) {
    std::vector<float> flat;
    flat.reserve(values.size() * N);
    for (const auto& v : values)
      for (int i = 0; i < N; ++i) flat.push_back(v[i]);
    json a = {{"bufferView", view(flat.data(), flat.size() * sizeof(float), kArrayBuffer)},
              {"componentType", kFloat},
              {"count", values.size()},
              {"type", N == 2 ? "VEC2" : "VEC3"}};
    if (with_bounds) {  // required for POSITION
      std::vector<float> lo(N, std::numeric_limits<float>::max()), hi(N, -lo[0]);
      for (const auto& v : values)
        for (int i = 0; i < N; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
      a["min"] = lo;
      a["max"] = hi;
    }
    return accessor(a);
  }

  int indices(const std::vector<std::uint32_t>& values) {
    return accessor({{"bufferView", view(values.data(), values.size() * 4, kElementArrayBuffer)},
                     {"componentType", kUnsignedInt},
                     {"count", values.size()},
                     {"type", "SCALAR"}});
  }

  std::vector<std::uint8_t>& bytes() {
    align();
    return bin_;
  }

 private:
  int accessor(const json& a) {
    doc_["accessors"].push_back(a);
    return static_cast<int>(doc_["accessors"].size()) - 1;
  }
  void align() { bin_.resize((bin_.size() + 3) & ~std::size_t{3}, 0); }

  json& doc_;
  std::vector<std::uint8_t> bin_;
};

json extrasOf(const SceneNode& node) {
  json extras = json::object();
  for (const auto& [key, value] : node.extras) extras[key] = value;
  return extras;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

std::vector<std::uint8_t> glbBytes(const ExhibitScene& scene) {
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "Cicerone"}}},
              {"scene", 0},
              {"bufferViews", json::array()},
              {"accessors", json::array()}};
  BufferBuilder buffer(doc);

  for (const auto& texture : scene.textures) {
    doc["images"].push_back(
        {{"name", texture.name},
         {"mimeType", "image/png"},
         {"bufferView", buffer.view(texture.png.data(), texture.png.size(), 0)}});
    doc["textures"].push_back({{"source", doc["images"].size() - 1}, {"sampler", 0}});
  }
  if (!scene.textures.empty())
    doc["samplers"] = {{{"magFilter", kLinear},
                        {"minFilter", kLinearMipmapLinear},
                        {"wrapS", kClampToEdge},
                        {"wrapT", kClampToEdge}}};

  bool any_unlit = false;
  for (const auto& m : scene.materials) {
    json pbr = {{"baseColorFactor", {m.color[0], m.color[1], m.color[2], m.color[3]}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 0.9}};
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    json material = {{"name", m.name}, {"pbrMetallicRoughness", pbr}};
    if (m.double_sided) material["doubleSided"] = true;
    if (m.unlit) {
      material["extensions"] = {{"KHR_materials_unlit", json::object()}};
      any_unlit = true;
    }
    doc["materials"].push_back(material);
  }
  if (any_unlit) doc["extensionsUsed"] = {"KHR_materials_unlit"};

  for (const auto& mesh : scene.meshes) {
    std::vector<Eigen::Vector3f> positions, normals;
    std::vector<Eigen::Vector2f> uvs;
    for (const auto& p : mesh.positions) positions.push_back(mapToYUp(p));
    for (const auto& n : mesh.normals) normals.push_back(mapToYUp(n));
    for (const auto& t : mesh.uvs) uvs.emplace_back(t.x(), 1.f - t.y());  // glTF: v from the top
    json attributes = {{"POSITION", buffer.floats(positions, true)}};
    if (!normals.empty()) attributes["NORMAL"] = buffer.floats(normals, false);
    if (!uvs.empty()) attributes["TEXCOORD_0"] = buffer.floats(uvs, false);
    json primitive = {{"attributes", attributes},
                      {"indices", buffer.indices(mesh.indices)},
                      {"mode", primitiveMode(mesh.primitive)}};
    if (mesh.material >= 0 && mesh.material < static_cast<int>(scene.materials.size()))
      primitive["material"] = mesh.material;
    doc["meshes"].push_back({{"name", mesh.name}, {"primitives", {primitive}}});
  }

  for (const auto& node : scene.nodes) {
    json n = {{"name", node.name}};
    if (node.mesh >= 0) n["mesh"] = node.mesh;
    if (!node.translation.isZero()) {
      const Eigen::Vector3d t = mapToYUp(node.translation);
      n["translation"] = {t.x(), t.y(), t.z()};
    }
    if (!node.children.empty()) n["children"] = node.children;
    if (!node.extras.empty()) n["extras"] = extrasOf(node);
    doc["nodes"].push_back(n);
  }
  doc["scenes"] = {{{"name", scene.root().name}, {"nodes", {0}}}};

  std::vector<std::uint8_t>& bin = buffer.bytes();
  if (bin.empty()) {  // glTF forbids empty arrays: a model with no geometry has no buffer
    doc.erase("bufferViews");
    doc.erase("accessors");
  } else {
    doc["buffers"] = {{{"byteLength", bin.size()}}};
  }
  std::string text = doc.dump();
  text.resize((text.size() + 3) & ~std::size_t{3}, ' ');  // JSON chunk padded with spaces

  std::vector<std::uint8_t> out;
  const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  out.reserve(total);
  appendU32(out, kGlbMagic);
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(text.size()));
  appendU32(out, kChunkJson);
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    appendU32(out, static_cast<std::uint32_t>(bin.size()));
    appendU32(out, kChunkBin);
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

Status writeGlb(const ExhibitScene& scene, const std::string& path) {
  return writeBytes(path, glbBytes(scene));
}

}  // namespace cicerone::exporting
