#include "core/topology/node.h"

#include <array>
#include <utility>

namespace cicerone::topology {

namespace {
constexpr std::array<std::pair<NodeCategory, const char*>, 6> kNames{{
    {NodeCategory::Exhibit, "exhibit"},
    {NodeCategory::Room, "room"},
    {NodeCategory::Door, "door"},
    {NodeCategory::Corner, "corner"},
    {NodeCategory::Exit, "exit"},
    {NodeCategory::Other, "other"},
}};
}  // namespace

const char* nodeCategoryName(NodeCategory category) {
  for (const auto& [c, name] : kNames)
    if (c == category) return name;
  return "other";
}

std::optional<NodeCategory> nodeCategoryFromName(const std::string& name) {
  for (const auto& [c, n] : kNames)
    if (name == n) return c;
  return std::nullopt;
}

}  // namespace cicerone::topology
