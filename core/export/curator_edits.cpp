#include "core/export/curator_edits.h"

#include <nlohmann/json.hpp>

#include "core/common/overloaded.h"
#include "core/modeling/plan_edit_json.h"
#include "core/topology/topology_edit_json.h"

namespace cicerone::exporting {

io::EditHistory encodeHistory(const CuratorHistory& history) {
  io::EditHistory stored;
  stored.applied = history.applied;
  for (const auto& e : history.edits) {
    stored.edits.push_back(std::visit(
        Overloaded{[](const topology::TopologyEdit& t) {
                     return R"({"layer":"topology","edit":)" + topology::topologyEditToJson(t) + "}";
                   },
                   [](const modeling::PlanEdit& p) {
                     return R"({"layer":"plan","edit":)" + modeling::planEditToJson(p) + "}";
                   }},
        e));
  }
  return stored;
}

Result<CuratorHistory> decodeHistory(const io::EditHistory& stored, const std::string& origin) {
  CuratorHistory history;
  history.applied = stored.applied;
  for (std::size_t i = 0; i < stored.edits.size(); ++i) {
    const std::string where = origin + ", undo step " + std::to_string(i + 1);
    const auto step = nlohmann::json::parse(stored.edits[i], nullptr, false);
    if (!step.is_object() || !step.contains("layer") || !step.contains("edit") || !step["layer"].is_string()) {
      return Error{where + ": not a {layer, edit} object"};
    }
    const std::string layer = step["layer"].get<std::string>();
    const std::string edit = step["edit"].dump();
    if (layer == "topology") {
      auto e = topology::topologyEditFromJson(edit, where);
      if (!e) return e.error();
      history.edits.emplace_back(std::move(*e));
    } else if (layer == "plan") {
      auto e = modeling::planEditFromJson(edit, where);
      if (!e) return e.error();
      history.edits.emplace_back(std::move(*e));
    } else {
      return Error{where + ": unknown layer '" + layer + "'"};
    }
  }
  return history;
}

std::vector<topology::TopologyEdit> topologyEditsInForce(const CuratorHistory& history) {
  std::vector<topology::TopologyEdit> out;
  for (std::size_t i = 0; i < history.applied && i < history.edits.size(); ++i)
    if (const auto* t = std::get_if<topology::TopologyEdit>(&history.edits[i])) out.push_back(*t);
  return out;
}

std::vector<modeling::PlanEdit> planEditsInForce(const CuratorHistory& history) {
  std::vector<modeling::PlanEdit> out;
  for (std::size_t i = 0; i < history.applied && i < history.edits.size(); ++i)
    if (const auto* p = std::get_if<modeling::PlanEdit>(&history.edits[i])) out.push_back(*p);
  return out;
}

}  // namespace cicerone::exporting
