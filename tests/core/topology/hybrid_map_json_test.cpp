// The hybrid map's JSON, the session store's cache of it: every field comes back exactly, ids go
// on where they stopped, and a damaged file is an error that says where, never a crash.
#include <gtest/gtest.h>

#include "core/topology/hybrid_map_json.h"
#include "tests/support/text_mutations.h"

using namespace cicerone;
using namespace cicerone::topology;

namespace {

Node node(NodeType type, const std::string& label, int key) {
  Node n;
  n.type = type;
  n.label = label;
  n.anchor.key = key;
  n.anchor.relative = geometry::Pose2(0.125, -0.25, 0.1);
  n.created = 1234567890.123456 + key;
  return n;
}

/// Four nodes, one of them removed (so the next id is not the highest + 1), a curator's edge, a
/// corrected pose, views on one node, and labels that JSON must escape.
HybridMap sampleMap() {
  HybridMap map;
  Node entrance = node(NodeType::User, "Entrance \"west\"\n", 1);
  entrance.category = NodeCategory::Door;
  entrance.notes = "Sala dell\u2019Arte \\ \t tab";
  entrance.offset = geometry::Pose2(0.8, 0.0, M_PI);
  const int a = map.addNode(entrance);
  const int r = map.addNode(node(NodeType::Robot, "R1", 2));
  const int gone = map.addNode(node(NodeType::Robot, "R2", 3));
  Node mill = node(NodeType::User, "The Mill", 4);
  mill.category = NodeCategory::Exhibit;
  const int m = map.addNode(mill);
  map.updatePoses([](int key) -> std::optional<geometry::Pose2> {
    return geometry::Pose2(1.0 / 3.0 * key, 0.1 * key, 0.7 * key);
  });
  map.removeNode(gone);
  map.moveNode(m, geometry::Pose2(5.000001, -2.5, -3.0));
  map.addEdge(a, m);
  map.setViews(r, std::make_shared<NodeViews>());
  return map;
}

void expectSamePose(const geometry::Pose2& a, const geometry::Pose2& b) {
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.theta(), b.theta());
}

std::string errorOf(const std::string& text) {
  auto r = hybridMapFromJson(text, "cache.json");
  EXPECT_FALSE(r) << text;
  return r ? std::string() : r.error().message;
}

const char* kHeader = R"("format": "cicerone-hybrid-map", "version": 1, )";

}  // namespace

TEST(HybridMapJson, RoundTripKeepsEveryFieldExactly) {
  const HybridMap map = sampleMap();
  auto back = hybridMapFromJson(hybridMapToJson(map), "cache.json");
  ASSERT_TRUE(back) << back.error().message;
  const HybridMap& read = back->map;
  ASSERT_EQ(read.nodes().size(), 3u);
  for (std::size_t i = 0; i < map.nodes().size(); ++i) {
    const Node& a = map.nodes()[i];
    const Node& b = read.nodes()[i];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.type, a.type);
    EXPECT_EQ(b.label, a.label);
    EXPECT_EQ(b.category, a.category);
    EXPECT_EQ(b.notes, a.notes);
    EXPECT_EQ(b.created, a.created);
    EXPECT_EQ(b.anchor.key, a.anchor.key);
    expectSamePose(b.anchor.relative, a.anchor.relative);
    expectSamePose(b.offset, a.offset);
    expectSamePose(b.pose, a.pose);
    ASSERT_EQ(b.corrected_pose.has_value(), a.corrected_pose.has_value());
    if (a.corrected_pose) expectSamePose(*b.corrected_pose, *a.corrected_pose);
    EXPECT_EQ(b.views, nullptr) << "views are images, stored apart";
  }
  EXPECT_EQ(read.nodes()[2].label, "The Mill");
  EXPECT_TRUE(read.nodes()[2].corrected_pose.has_value());
  EXPECT_EQ(read.nodes()[0].notes, "Sala dell\u2019Arte \\ \t tab");
  EXPECT_EQ(back->nodes_with_views, std::set<int>{2});

  ASSERT_EQ(read.edges().size(), map.edges().size());
  for (std::size_t i = 0; i < map.edges().size(); ++i) {
    EXPECT_EQ(read.edges()[i].from, map.edges()[i].from);
    EXPECT_EQ(read.edges()[i].to, map.edges()[i].to);
    EXPECT_EQ(read.edges()[i].added_by_curator, map.edges()[i].added_by_curator);
    expectSamePose(read.edges()[i].relative, map.edges()[i].relative);
  }
  EXPECT_TRUE(read.connected(1, 4));
  EXPECT_TRUE(read.edges().back().added_by_curator);
  // Node 3 was removed: its id is never handed out again, so old edits cannot hit a new node.
  EXPECT_EQ(read.lastNodeId(), 4);
  EXPECT_EQ(read.nextId(), 5);
  HybridMap grown = read;
  EXPECT_EQ(grown.addNode(node(NodeType::Robot, "R3", 5)), 5);
  EXPECT_TRUE(grown.connected(4, 5)) << "the path goes on from the last node";
}

TEST(HybridMapJson, AnEmptyMapRoundTrips) {
  auto back = hybridMapFromJson(hybridMapToJson(HybridMap{}), "empty.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(back->map.nodes().empty());
  EXPECT_EQ(back->map.nextId(), 1);
  EXPECT_EQ(back->map.lastNodeId(), 0);
}

TEST(HybridMapJson, BadFilesAreReportedWithTheOriginAndThePlace) {
  auto expectError = [](const std::string& text, const std::string& expected) {
    const std::string message = errorOf(text);
    EXPECT_EQ(message.rfind("cache.json: ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  };
  expectError("", "not valid JSON (at byte");
  expectError("{\"format\": ", "not valid JSON");
  expectError("[1, 2]", "expected an object");
  expectError(R"({"format": "cicerone-floorplan", "version": 1})", "\"format\" must be");
  expectError(R"({"format": "cicerone-hybrid-map", "version": 9})", "version 9 is newer");
  expectError(std::string("{") + kHeader + R"("edges": []})", "\"nodes\" must be an array");
  // One good node, then each field broken in turn.
  const std::string good_node =
      R"({"id": 1, "type": "user", "label": "A", "category": "room", "notes": "", "created": 0,
          "pose": {"x": 0, "y": 0, "theta": 0}, "anchor": {"key": 3, "relative": {"x": 0, "y": 0,
          "theta": 0}}, "offset": {"x": 0, "y": 0, "theta": 0}, "corrected_pose": null,
          "has_views": false})";
  auto doc = [&](const std::string& second_node, const std::string& edges = "[]") {
    return std::string("{") + kHeader + R"("next_id": 9, "last_node": 1, "nodes": [)" + good_node +
           (second_node.empty() ? "" : ", " + second_node) + "], \"edges\": " + edges + "}";
  };
  ASSERT_TRUE(hybridMapFromJson(doc(""), "cache.json")) << errorOf(doc(""));
  auto node2 = [&](const std::string& from, const std::string& to) {
    std::string n = good_node;
    n.replace(n.find(from), from.size(), to);
    return n;
  };
  expectError(doc(good_node), "nodes[1]: id 1 is used twice");
  expectError(doc(node2("\"id\": 1", "\"id\": 0")), "nodes[1]: \"id\" must be in 1 ..");
  expectError(doc(node2("\"id\": 1", "\"id\": 2.5")), "nodes[1]: \"id\" must be an integer");
  expectError(doc(node2("\"id\": 1", "\"id\": 99999999999")), "nodes[1]: \"id\" must be in");
  expectError(doc(node2("\"type\": \"user\"", "\"type\": \"ghost\"")), "nodes[1]: \"type\"");
  expectError(doc(node2("\"room\"", "\"kitchen\"")), "nodes[1]: \"category\" \"kitchen\"");
  expectError(doc(node2("\"label\": \"A\", ", "")), "nodes[1]: \"label\" must be a string");
  expectError(doc(node2("\"created\": 0", "\"created\": \"noon\"")),
              "\"created\" must be a number");
  expectError(doc(node2("\"pose\": {\"x\": 0", "\"pose\": {\"x\": []")),
              "nodes[1]: pose: \"x\" must be a number");
  expectError(doc(node2("\"key\": 3", "\"key\": -7")), "nodes[1]: anchor: \"key\" must be in");
  expectError(doc(node2("\"has_views\": false", "\"has_views\": 1")),
              "\"has_views\" must be true or false");
  expectError(doc(node2("\"corrected_pose\": null", "\"corrected_pose\": 4")),
              "nodes[1]: corrected_pose: expected an object");
  const std::string edge = R"({"from": 1, "to": 2, "relative": {"x": 1, "y": 0, "theta": 0},
                               "added_by_curator": false})";
  const std::string second = node2("\"id\": 1", "\"id\": 2");
  ASSERT_TRUE(hybridMapFromJson(doc(second, "[" + edge + "]"), "cache.json"));
  expectError(doc("", "[" + edge + "]"), "edges[0]: node 2 is not in \"nodes\"");
  std::string loop = edge;
  loop.replace(loop.find("\"to\": 2"), 7, "\"to\": 1");
  expectError(doc(second, "[" + loop + "]"), "edges[0]: an edge from node 1 to itself");
  std::string low_next = doc("");
  low_next.replace(low_next.find("\"next_id\": 9"), 12, "\"next_id\": 1");
  expectError(low_next, "\"next_id\" must be in 2 ..");
  std::string bad_last = doc("");
  bad_last.replace(bad_last.find("\"last_node\": 1"), 14, "\"last_node\": 5");
  expectError(bad_last, "\"last_node\" 5 is not in \"nodes\"");
}

// Fuzz-style: every cut of a good file is an error (a cache cut short by a crash must not load
// half a map), and thousands of mutated files each give a map or an error, never a crash.
TEST(HybridMapJson, DamagedFilesNeverCrashAndCutFilesNeverLoad) {
  const std::string good = hybridMapToJson(sampleMap());
  const std::size_t end = good.find_last_not_of("\n") + 1;
  for (std::size_t n = 0; n < end; ++n) {
    auto r = hybridMapFromJson(good.substr(0, n), "cut.json");
    ASSERT_FALSE(r) << "a file cut at byte " << n << " was read";
    EXPECT_EQ(r.error().message.rfind("cut.json: ", 0), 0u);
  }
  int parsed = 0;
  test_support::forEachMutation(good, 3000, 11, [&](const std::string& text) {
    Result<StoredHybridMap> r = Error{""};
    EXPECT_NO_THROW(r = hybridMapFromJson(text, "fuzz.json")) << text;
    if (r) {
      ++parsed;
      // What is read is a consistent map: every edge joins two of its nodes.
      for (const Edge& e : r->map.edges())
        EXPECT_TRUE(r->map.find(e.from) && r->map.find(e.to)) << text;
    } else {
      EXPECT_EQ(r.error().message.rfind("fuzz.json: ", 0), 0u) << r.error().message;
    }
  });
  EXPECT_GT(parsed, 0);
}
