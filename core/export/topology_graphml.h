#pragma once

#include <string>

#include "core/topology/hybrid_map.h"

namespace cicerone::exporting {

/// The topological map as GraphML (graphml.graphdrawing.org), for graph tools such as yEd,
/// Gephi or NetworkX: one <node id="n<id>"> per node with data keys label, type (user|robot),
/// category, notes, x, y (m) and theta (rad) in the map frame; one undirected <edge> per edge
/// with data keys added_by_curator and length (m, between the two nodes).
std::string hybridMapToGraphml(const topology::HybridMap& map, const std::string& title);

}  // namespace cicerone::exporting
