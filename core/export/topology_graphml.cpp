#include "core/export/topology_graphml.h"

#include <locale>
#include <sstream>

#include "core/common/xml_text.h"
#include "core/topology/hybrid_map_json.h"

namespace cicerone::exporting {
namespace {

struct Key {
  const char* id;
  const char* domain;  // "node" or "edge"
  const char* type;    // GraphML attr.type
};
constexpr Key kKeys[] = {
    {"label", "node", "string"},    {"type", "node", "string"},
    {"category", "node", "string"}, {"notes", "node", "string"},
    {"x", "node", "double"},        {"y", "node", "double"},
    {"theta", "node", "double"},    {"added_by_curator", "edge", "boolean"},
    {"length", "edge", "double"},
};

}  // namespace

std::string hybridMapToGraphml(const topology::HybridMap& map, const std::string& title) {
  std::ostringstream xml;
  xml.imbue(std::locale::classic());  // a decimal point whatever the application's locale
  xml.precision(10);
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\"\n"
      << "    xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
      << "    xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
         "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
  for (const Key& k : kKeys)
    xml << "  <key id=\"" << k.id << "\" for=\"" << k.domain << "\" attr.name=\"" << k.id
        << "\" attr.type=\"" << k.type << "\"/>\n";
  xml << "  <graph id=\"topology\" edgedefault=\"undirected\">\n"
      << "    <desc>" << escapeXml(title) << " (map frame, metres and radians)</desc>\n";
  auto data = [&](const char* key, const auto& value) {
    xml << "      <data key=\"" << key << "\">" << value << "</data>\n";
  };
  for (const topology::Node& n : map.nodes()) {
    xml << "    <node id=\"n" << n.id << "\">\n";
    data("label", escapeXml(n.label));
    data("type", topology::nodeTypeName(n.type));
    data("category", topology::nodeCategoryName(n.category));
    data("notes", escapeXml(n.notes));
    data("x", n.pose.x());
    data("y", n.pose.y());
    data("theta", n.pose.theta());
    xml << "    </node>\n";
  }
  for (std::size_t i = 0; i < map.edges().size(); ++i) {
    const topology::Edge& e = map.edges()[i];
    xml << "    <edge id=\"e" << i << "\" source=\"n" << e.from << "\" target=\"n" << e.to
        << "\">\n";
    data("added_by_curator", e.added_by_curator ? "true" : "false");
    const topology::Node* a = map.find(e.from);
    const topology::Node* b = map.find(e.to);
    if (a && b) data("length", a->pose.distanceTo(b->pose));
    xml << "    </edge>\n";
  }
  xml << "  </graph>\n</graphml>\n";
  return xml.str();
}

}  // namespace cicerone::exporting
