#include "core/export/web3d_writers.h"

#include "core/common/text_file.h"
#include "core/common/xml_text.h"

#include <cstdio>
#include <sstream>

#include "core/export/model_axes.h"
#include "core/export/model_files.h"

namespace cicerone::exporting {
namespace {

/// A number to 0.1 mm, without trailing zeros ("1.5", "-0.25", "3").
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s(buf);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string vec(const Eigen::Vector3f& v) {
  return num(v.x()) + ' ' + num(v.y()) + ' ' + num(v.z());
}

/// The mesh's arrays as Web3D field values, in y-up axes: comma-separated tuples.
struct ShapeArrays {
  std::string points, normals, uvs, index;
};

ShapeArrays shapeArrays(const SceneMesh& mesh) {
  ShapeArrays a;
  auto sep = [](std::string& s) {
    if (!s.empty()) s += ", ";
  };
  for (const auto& p : mesh.positions) sep(a.points), a.points += vec(mapToYUp(p));
  for (const auto& n : mesh.normals) sep(a.normals), a.normals += vec(mapToYUp(n));
  for (const auto& t : mesh.uvs) sep(a.uvs), a.uvs += num(t.x()) + ' ' + num(t.y());
  const std::size_t per = mesh.primitive == Primitive::Triangles ? 3 : 2;
  for (std::size_t i = 0; i + per <= mesh.indices.size(); i += per) {
    sep(a.index);
    for (std::size_t k = 0; k < per; ++k) a.index += std::to_string(mesh.indices[i + k]) + ' ';
    a.index += "-1";
  }
  return a;
}

std::string colorOf(const SceneMaterial& m) {
  return num(m.color[0]) + ' ' + num(m.color[1]) + ' ' + num(m.color[2]);
}

/// X3D strings (MFString items): backslash and double quote escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

/// VRML strings: VRML 97 allows \" in strings, but readers such as VTK's importer reject the
/// whole file for it, so double quotes become single ones and backslashes slashes.
std::string vrmlQuoted(std::string s) {
  for (char& c : s) {
    if (c == '"') c = '\'';
    if (c == '\\') c = '/';
  }
  return quoted(s);
}

const SceneMaterial* materialOf(const ExhibitScene& scene, const SceneMesh& mesh) {
  if (mesh.material < 0 || mesh.material >= static_cast<int>(scene.materials.size()))
    return nullptr;
  return &scene.materials[mesh.material];
}

std::string textureUrl(const ExhibitScene& scene, const SceneMaterial* m,
                       const std::string& model_path) {
  if (!m || m->texture < 0 || m->texture >= static_cast<int>(scene.textures.size())) return {};
  return textureFileName(model_path, scene.textures[m->texture]);
}

// ---- VRML 97 --------------------------------------------------------------------------------

void vrmlShape(std::ostringstream& out, const ExhibitScene& scene, const SceneMesh& mesh,
               const std::string& model_path, const std::string& pad) {
  const SceneMaterial* m = materialOf(scene, mesh);
  const ShapeArrays a = shapeArrays(mesh);
  out << pad << "Shape {\n" << pad << "  appearance Appearance {\n";
  if (m) {
    // Lines and points have no normals to light them: their colour is emitted.
    out << pad << "    material Material { " << (m->unlit ? "emissiveColor " : "diffuseColor ")
        << colorOf(*m) << " transparency " << num(1.0 - m->color[3]) << " }\n";
    if (const std::string url = textureUrl(scene, m, model_path); !url.empty())
      out << pad << "    texture ImageTexture { url " << vrmlQuoted(url)
          << " repeatS FALSE repeatT FALSE }\n";
  }
  out << pad << "  }\n";
  const std::string coord = pad + "    coord Coordinate { point [ " + a.points + " ] }\n";
  switch (mesh.primitive) {
    case Primitive::Triangles:
      out << pad << "  geometry IndexedFaceSet {\n" << pad << "    solid FALSE\n" << coord;
      if (!a.normals.empty())
        out << pad << "    normal Normal { vector [ " << a.normals << " ] }\n";
      if (!a.uvs.empty())
        out << pad << "    texCoord TextureCoordinate { point [ " << a.uvs << " ] }\n";
      out << pad << "    coordIndex [ " << a.index << " ]\n" << pad << "  }\n";
      break;
    case Primitive::Lines:
      out << pad << "  geometry IndexedLineSet {\n"
          << coord << pad << "    coordIndex [ " << a.index << " ]\n"
          << pad << "  }\n";
      break;
    case Primitive::Points:
      out << pad << "  geometry PointSet {\n" << coord << pad << "  }\n";
      break;
  }
  out << pad << "}\n";
}

void vrmlNode(std::ostringstream& out, const ExhibitScene& scene, int index,
              const std::string& model_path, const std::string& pad) {
  const SceneNode& node = scene.nodes[index];
  out << pad << "DEF " << node.name << " Transform {\n";
  if (!node.translation.isZero())
    out << pad << "  translation " << vec(mapToYUp(node.translation).cast<float>()) << "\n";
  out << pad << "  children [\n";
  if (node.mesh >= 0) vrmlShape(out, scene, scene.meshes[node.mesh], model_path, pad + "    ");
  for (int child : node.children) vrmlNode(out, scene, child, model_path, pad + "    ");
  out << pad << "  ]\n" << pad << "}\n";
}

// ---- X3D ------------------------------------------------------------------------------------

void x3dShape(std::ostringstream& out, const ExhibitScene& scene, const SceneMesh& mesh,
              const std::string& model_path, const std::string& pad) {
  const SceneMaterial* m = materialOf(scene, mesh);
  const ShapeArrays a = shapeArrays(mesh);
  out << pad << "<Shape>\n" << pad << "  <Appearance>\n";
  if (m) {
    out << pad << "    <Material " << (m->unlit ? "emissiveColor" : "diffuseColor") << "='"
        << colorOf(*m) << "' transparency='" << num(1.0 - m->color[3]) << "'/>\n";
    if (const std::string url = textureUrl(scene, m, model_path); !url.empty())
      out << pad << "    <ImageTexture url='" << escapeXml(quoted(url))
          << "' repeatS='false' repeatT='false'/>\n";
  }
  out << pad << "  </Appearance>\n";
  const std::string coord = pad + "    <Coordinate point='" + a.points + "'/>\n";
  switch (mesh.primitive) {
    case Primitive::Triangles:
      out << pad << "  <IndexedFaceSet solid='false' coordIndex='" << a.index << "'>\n" << coord;
      if (!a.normals.empty()) out << pad << "    <Normal vector='" << a.normals << "'/>\n";
      if (!a.uvs.empty()) out << pad << "    <TextureCoordinate point='" << a.uvs << "'/>\n";
      out << pad << "  </IndexedFaceSet>\n";
      break;
    case Primitive::Lines:
      out << pad << "  <IndexedLineSet coordIndex='" << a.index << "'>\n"
          << coord << pad << "  </IndexedLineSet>\n";
      break;
    case Primitive::Points:
      out << pad << "  <PointSet>\n" << coord << pad << "  </PointSet>\n";
      break;
  }
  out << pad << "</Shape>\n";
}

void x3dNode(std::ostringstream& out, const ExhibitScene& scene, int index,
             const std::string& model_path, const std::string& pad) {
  const SceneNode& node = scene.nodes[index];
  out << pad << "<Transform DEF='" << escapeXml(node.name) << "'";
  if (!node.translation.isZero())
    out << " translation='" << vec(mapToYUp(node.translation).cast<float>()) << "'";
  out << ">\n";
  if (!node.extras.empty()) {
    out << pad << "  <MetadataSet containerField='metadata' name='cicerone'>\n";
    for (const auto& [key, value] : node.extras)
      out << pad << "    <MetadataString name='" << escapeXml(key) << "' value='"
          << escapeXml(quoted(value)) << "'/>\n";
    out << pad << "  </MetadataSet>\n";
  }
  if (node.mesh >= 0) x3dShape(out, scene, scene.meshes[node.mesh], model_path, pad + "  ");
  for (int child : node.children) x3dNode(out, scene, child, model_path, pad + "  ");
  out << pad << "</Transform>\n";
}

std::string extra(const SceneNode& node, const std::string& key) {
  for (const auto& [k, v] : node.extras)
    if (k == key) return v;
  return {};
}

}  // namespace

std::string vrmlText(const ExhibitScene& scene, const std::string& model_path) {
  std::ostringstream out;
  const std::string title = extra(scene.root(), "title");
  out << "#VRML V2.0 utf8\n"
      << "# Cicerone model. Metres, y up: map x (east) is x, map y (north) is -z.\n";
  // VRML 97 has no metadata fields: the U-nodes' labels go into WorldInfo's info strings.
  out << "WorldInfo {\n  title " << vrmlQuoted(title.empty() ? "Cicerone model" : title)
      << "\n  info [ \"generator: Cicerone\", \"units: m\"";
  for (const auto& node : scene.nodes)
    if (extra(node, "cicerone_type") == "user_node")
      out << ",\n    "
          << vrmlQuoted(node.name + ": " + extra(node, "label") + " (" + extra(node, "category") +
                        ") " + extra(node, "notes"));
  out << " ]\n}\nNavigationInfo { type [ \"EXAMINE\", \"ANY\" ] }\n";
  vrmlNode(out, scene, 0, model_path, "");
  return out.str();
}

std::string x3dText(const ExhibitScene& scene, const std::string& model_path) {
  std::ostringstream out;
  const std::string title = extra(scene.root(), "title");
  out << "<?xml version='1.0' encoding='UTF-8'?>\n"
      << "<!DOCTYPE X3D PUBLIC 'ISO//Web3D//DTD X3D 3.3//EN' "
         "'http://www.web3d.org/specifications/x3d-3.3.dtd'>\n"
      << "<X3D profile='Interchange' version='3.3'>\n  <head>\n"
      << "    <meta name='title' content='" << escapeXml(title) << "'/>\n"
      << "    <meta name='generator' content='Cicerone'/>\n"
      << "    <meta name='description' content='Metres, y up: map x (east) is x, map y "
         "(north) is -z.'/>\n  </head>\n  <Scene>\n"
      << "    <WorldInfo title='" << escapeXml(title) << "'/>\n";
  x3dNode(out, scene, 0, model_path, "    ");
  out << "  </Scene>\n</X3D>\n";
  return out.str();
}

Status writeVrml(const ExhibitScene& scene, const std::string& path) {
  if (auto s = writeTextFile(path, vrmlText(scene, path)); !s) return s;
  return writeTextureFiles(scene, path);
}

Status writeX3d(const ExhibitScene& scene, const std::string& path) {
  if (auto s = writeTextFile(path, x3dText(scene, path)); !s) return s;
  return writeTextureFiles(scene, path);
}

}  // namespace cicerone::exporting
