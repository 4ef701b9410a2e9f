#include "core/topology/topology_edit_json.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/common/json_fields.h"
#include "core/common/overloaded.h"
#include "core/topology/pose_json.h"

namespace cicerone::topology {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "cicerone-topology-edits";
constexpr int kVersion = 1;
constexpr int kMaxId = std::numeric_limits<int>::max() - 1;

Json editToJson(const TopologyEdit& edit) {
  return std::visit(Overloaded{
                        [](const MoveNodeEdit& e) -> Json {
                          return {{"edit", "move"}, {"id", e.id}, {"pose", poseToJson(e.pose)}};
                        },
                        [](const RelabelEdit& e) -> Json {
                          return {{"edit", "relabel"},
                                  {"id", e.id},
                                  {"label", e.label},
                                  {"category", nodeCategoryName(e.category)},
                                  {"notes", e.notes}};
                        },
                        [](const RemoveNodeEdit& e) -> Json {
                          return {{"edit", "remove"}, {"id", e.id}};
                        },
                        [](const MergeNodesEdit& e) -> Json {
                          return {{"edit", "merge"}, {"kept", e.kept}, {"removed", e.removed}};
                        },
                        [](const AddEdgeEdit& e) -> Json {
                          return {{"edit", "add_edge"}, {"from", e.from}, {"to", e.to}};
                        },
                    },
                    edit);
}

TopologyEdit editFromJson(const json::Fields& item) {
  const std::string kind = item.string("edit");
  auto id = [&](const char* key) { return item.integer(key, 1, kMaxId); };
  if (kind == "move") return MoveNodeEdit{id("id"), poseFromJson(item.object("pose"))};
  if (kind == "relabel") {
    RelabelEdit e{id("id"), item.string("label"), NodeCategory::Other, item.string("notes")};
    const auto category = nodeCategoryFromName(item.string("category"));
    if (!category) item.fail("\"category\" \"" + item.string("category") + "\" is unknown");
    e.category = *category;
    return e;
  }
  if (kind == "remove") return RemoveNodeEdit{id("id")};
  if (kind == "merge") return MergeNodesEdit{id("kept"), id("removed")};
  if (kind == "add_edge") return AddEdgeEdit{id("from"), id("to")};
  item.fail("\"edit\" \"" + kind + "\" is unknown (move, relabel, remove, merge, add_edge)");
}

}  // namespace

std::string topologyEditToJson(const TopologyEdit& edit) { return editToJson(edit).dump(); }

std::string topologyEditsToJson(const std::vector<TopologyEdit>& edits) {
  Json items = Json::array();
  for (const auto& e : edits) items.push_back(editToJson(e));
  return json::listDocument(kFormat, kVersion, "edits", std::move(items));
}

Result<TopologyEdit> topologyEditFromJson(const std::string& text, const std::string& origin) {
  return json::decode(text, origin,
                      [&](const Json& value) { return editFromJson(json::Fields(value, origin)); });
}

Result<std::vector<TopologyEdit>> topologyEditsFromJson(const std::string& text,
                                                        const std::string& origin) {
  return json::decodeList(text, origin, kFormat, kVersion, "edits", editFromJson);
}

}  // namespace cicerone::topology
