#pragma once

#include <set>
#include <string>

#include "core/common/result.h"
#include "core/topology/hybrid_map.h"

namespace cicerone::topology {

/// hybrid-map JSON: {"format": "cicerone-hybrid-map", "version": 1, "frame": "map", "units": "m",
///  "next_id", "last_node",
///  "nodes": [{"id", "type": "user"|"robot", "label", "category", "notes", "created",
///             "revisited" (map completion's visit, source time) or null, "pose": {"x", "y", "theta"}, "anchor": {"key", "relative": pose}, "offset": pose,
///             "corrected_pose": pose or null, "has_views"}],
///  "edges": [{"from", "to", "relative": pose, "added_by_curator"}]}
/// Numbers at full precision: the session store caches the map in it and reads it back exactly.
/// The look-around views are not in it (they are images, stored apart), only whether they exist.
std::string hybridMapToJson(const HybridMap& map);

/// A map read back; its nodes have no views: `nodes_with_views` says which ones had them.
struct StoredHybridMap {
  HybridMap map;
  std::set<int> nodes_with_views;
};
/// Reads what hybridMapToJson wrote. Anything else (not JSON, a field missing or of the wrong
/// type, a duplicate id, an edge to no node) is an Error that names `origin` and the place.
Result<StoredHybridMap> hybridMapFromJson(const std::string& text, const std::string& origin);

const char* nodeTypeName(NodeType type);

}  // namespace cicerone::topology
