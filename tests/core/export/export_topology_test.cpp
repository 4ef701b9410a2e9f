// The topological map as GraphML (read back by an independent XML parser) and as JSON through
// the one export entry point.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/export/export_2d.h"
#include "core/topology/hybrid_map_json.h"
#include "tests/core/export/xml_summary.h"

using namespace cicerone;
using namespace cicerone::exporting;
using test_support::findElements;

namespace {

SessionResults tour() {
  SessionResults r;
  r.title = "Tour <1>";
  topology::Node entrance;
  entrance.type = topology::NodeType::User;
  entrance.label = "Entrance & hall";
  entrance.category = topology::NodeCategory::Door;
  entrance.pose = geometry::Pose2(1.0, 2.0, 0.5);
  topology::Node r1;
  r1.pose = geometry::Pose2(4.0, 6.0, -1.25);
  topology::Node mill = entrance;
  mill.label = "Mill";
  mill.category = topology::NodeCategory::Exhibit;
  mill.notes = "turn \"left\"";
  mill.pose = geometry::Pose2(4.0, 2.0, 3.0);
  const int a = r.topology.addNode(entrance);
  r.topology.addNode(r1);
  const int m = r.topology.addNode(mill);
  r.topology.addEdge(a, m);
  return r;
}

std::string artifact(const std::string& name) {
  return (std::filesystem::path(CICERONE_ARTIFACTS_DIR) / name).string();
}

}  // namespace

TEST(ExportGraphml, NodesWithTheirDataAndEdgesParseAsGraphml) {
  const std::string path = artifact("export_topology.graphml");
  ASSERT_TRUE(writeExport2d(tour(), Format2d::Graphml, path));
  const nlohmann::json doc = test_support::readXml(path);
  ASSERT_FALSE(doc.is_discarded());
  EXPECT_EQ(doc["tag"], "graphml");
  EXPECT_EQ(doc["namespace"], "http://graphml.graphdrawing.org/xmlns");

  // Every data key is declared, for nodes or edges, before the graph.
  std::map<std::string, std::string> keys;  // id -> for
  for (const auto& k : findElements(doc, "key")) {
    EXPECT_EQ(k["attrib"]["id"], k["attrib"]["attr.name"]);
    keys[k["attrib"]["id"]] = k["attrib"]["for"];
  }
  for (const char* node_key : {"label", "type", "category", "x", "y", "theta"})
    EXPECT_EQ(keys[node_key], "node") << node_key;
  EXPECT_EQ(keys["added_by_curator"], "edge");
  const auto graphs = findElements(doc, "graph");
  ASSERT_EQ(graphs.size(), 1u);
  EXPECT_EQ(graphs[0]["attrib"]["edgedefault"], "undirected");

  const auto nodes = findElements(doc, "node");
  ASSERT_EQ(nodes.size(), 3u);
  auto data = [](const nlohmann::json& element) {
    std::map<std::string, std::string> values;
    for (const auto& d : element["children"])
      if (d["tag"] == "data") values[d["attrib"]["key"]] = d["text"];
    return values;
  };
  for (const auto& n : nodes)
    for (const auto& [key, value] : data(n))
      EXPECT_EQ(keys[key], "node") << "undeclared key " << key;
  auto mill = data(nodes[2]);
  EXPECT_EQ(nodes[2]["attrib"]["id"], "n3");
  EXPECT_EQ(mill["label"], "Mill");
  EXPECT_EQ(mill["type"], "user");
  EXPECT_EQ(mill["category"], "exhibit");
  EXPECT_EQ(mill["notes"], "turn \"left\"");
  EXPECT_DOUBLE_EQ(std::stod(mill["x"]), 4.0);
  EXPECT_DOUBLE_EQ(std::stod(mill["y"]), 2.0);
  EXPECT_DOUBLE_EQ(std::stod(mill["theta"]), 3.0);
  EXPECT_EQ(data(nodes[0])["label"], "Entrance & hall");
  EXPECT_EQ(data(nodes[1])["type"], "robot");
  EXPECT_DOUBLE_EQ(std::stod(data(nodes[1])["theta"]), -1.25);

  // The path n1 - n2 - n3 and the curator's n1 - n3, each joining declared nodes.
  const auto edges = findElements(doc, "edge");
  ASSERT_EQ(edges.size(), 3u);
  std::vector<std::pair<std::string, std::string>> ends;
  for (const auto& e : edges)
    ends.emplace_back(e["attrib"]["source"].get<std::string>(),
                      e["attrib"]["target"].get<std::string>());
  EXPECT_EQ(ends, (std::vector<std::pair<std::string, std::string>>{
                      {"n1", "n2"}, {"n2", "n3"}, {"n1", "n3"}}));
  EXPECT_EQ(data(edges[0])["added_by_curator"], "false");
  EXPECT_EQ(data(edges[2])["added_by_curator"], "true");
  EXPECT_DOUBLE_EQ(std::stod(data(edges[2])["length"]), 3.0) << "from (1, 2) to (4, 2)";
}

TEST(ExportJson, TheTopologicalMapReadsBack) {
  const SessionResults results = tour();
  const std::string path = artifact("export_topology.json");
  ASSERT_TRUE(writeExport2d(results, Format2d::Json, path));
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  // An independent reader sees the node ids and labels ...
  const auto doc = nlohmann::json::parse(text.str());
  ASSERT_EQ(doc["nodes"].size(), 3u);
  EXPECT_EQ(doc["nodes"][0]["label"], "Entrance & hall");
  EXPECT_EQ(doc["nodes"][2]["pose"]["theta"], 3.0);
  EXPECT_EQ(doc["edges"][2]["added_by_curator"], true);
  // ... and Cicerone's own reader the whole map.
  auto back = topology::hybridMapFromJson(text.str(), path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->map.nodes().size(), 3u);
  EXPECT_TRUE(back->map.connected(1, 3));
}
