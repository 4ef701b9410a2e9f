#include "core/topology/hybrid_map_json.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/common/json_fields.h"
#include "core/topology/pose_json.h"

namespace cicerone::topology {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "cicerone-hybrid-map";
constexpr int kVersion = 1;
constexpr int kMaxId = std::numeric_limits<int>::max() - 1;

Node nodeFromJson(const json::Fields& item, bool& has_views) {
  Node n;
  n.id = item.integer("id", 1, kMaxId);
  const std::string type = item.string("type");
  if (type == nodeTypeName(NodeType::User))
    n.type = NodeType::User;
  else if (type == nodeTypeName(NodeType::Robot))
    n.type = NodeType::Robot;
  else
    item.fail("\"type\" must be \"user\" or \"robot\", not \"" + type + "\"");
  n.label = item.string("label");
  const auto category = nodeCategoryFromName(item.string("category"));
  if (!category) item.fail("\"category\" \"" + item.string("category") + "\" is unknown");
  n.category = *category;
  n.notes = item.string("notes");
  n.created = item.number("created");
  if (item.hasValue("revisited")) n.revisited = item.number("revisited");
  n.pose = poseFromJson(item.object("pose"));
  const json::Fields anchor = item.object("anchor");
  n.anchor.key = anchor.integer("key", -1, kMaxId);
  n.anchor.relative = poseFromJson(anchor.object("relative"));
  n.offset = poseFromJson(item.object("offset"));
  if (item.hasValue("corrected_pose"))
    n.corrected_pose = poseFromJson(item.object("corrected_pose"));
  has_views = item.boolean("has_views");
  return n;
}

}  // namespace

const char* nodeTypeName(NodeType type) { return type == NodeType::User ? "user" : "robot"; }

std::string hybridMapToJson(const HybridMap& map) {
  Json nodes = Json::array(), edges = Json::array();
  for (const Node& n : map.nodes())
    nodes.push_back(
        {{"id", n.id},
         {"type", nodeTypeName(n.type)},
         {"label", n.label},
         {"category", nodeCategoryName(n.category)},
         {"notes", n.notes},
         {"created", n.created},
         {"revisited", n.revisited ? Json(*n.revisited) : Json()},
         {"pose", poseToJson(n.pose)},
         {"anchor", {{"key", n.anchor.key}, {"relative", poseToJson(n.anchor.relative)}}},
         {"offset", poseToJson(n.offset)},
         {"corrected_pose", n.corrected_pose ? poseToJson(*n.corrected_pose) : Json()},
         {"has_views", n.views != nullptr}});
  for (const Edge& e : map.edges())
    edges.push_back({{"from", e.from},
                     {"to", e.to},
                     {"relative", poseToJson(e.relative)},
                     {"added_by_curator", e.added_by_curator}});
  const Json doc = {{"format", kFormat}, {"version", kVersion},     {"frame", "map"},
                    {"units", "m"},      {"next_id", map.nextId()}, {"last_node", map.lastNodeId()},
                    {"nodes", nodes},    {"edges", edges}};
  return doc.dump(1) + "\n";
}

Result<StoredHybridMap> hybridMapFromJson(const std::string& text, const std::string& origin) {
  return json::decode(text, origin, [&](const Json& value) {
    const json::Fields doc(value, origin);
    json::expectFormat(doc, kFormat, kVersion);
    const Json& node_items = doc.array("nodes");
    const Json& edge_items = doc.array("edges");
    StoredHybridMap stored;
    std::vector<Node> nodes;
    std::set<int> ids;
    for (std::size_t i = 0; i < node_items.size(); ++i) {
      const auto item = json::Fields::element(node_items, i, origin + ": nodes");
      bool has_views = false;
      Node n = nodeFromJson(item, has_views);
      if (!ids.insert(n.id).second) item.fail("id " + std::to_string(n.id) + " is used twice");
      if (has_views) stored.nodes_with_views.insert(n.id);
      nodes.push_back(std::move(n));
    }
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < edge_items.size(); ++i) {
      const auto item = json::Fields::element(edge_items, i, origin + ": edges");
      Edge e;
      e.from = item.integer("from", 1, kMaxId);
      e.to = item.integer("to", 1, kMaxId);
      for (int id : {e.from, e.to})
        if (!ids.count(id)) item.fail("node " + std::to_string(id) + " is not in \"nodes\"");
      if (e.from == e.to) item.fail("an edge from node " + std::to_string(e.from) + " to itself");
      e.relative = poseFromJson(item.object("relative"));
      e.added_by_curator = item.boolean("added_by_curator");
      edges.push_back(e);
    }
    const int highest = ids.empty() ? 0 : *ids.rbegin();
    const int next_id = doc.integer("next_id", highest + 1, kMaxId + 1);
    const int last_node = doc.integer("last_node", 0, kMaxId);
    if (last_node != 0 && !ids.count(last_node))
      doc.fail("\"last_node\" " + std::to_string(last_node) + " is not in \"nodes\"");
    stored.map = HybridMap::restore(std::move(nodes), std::move(edges), next_id, last_node);
    return stored;
  });
}

}  // namespace cicerone::topology
