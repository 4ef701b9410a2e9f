#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

namespace {

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

const char* kMinimal = R"({
  "walls": [{"id": "w", "polyline": [[0, 0], [4, 0]]}],
  "robot_start": {"x": 1, "y": 1, "theta": 0},
  "curator_start": [2.5, 1]
})";

std::string errorOf(const std::string& text) {
  const auto r = parseWorld(text, "test.json");
  return r.ok() ? std::string("(no error)") : r.error().message;
}

}  // namespace

TEST(WorldLoader, ShippedMuseumLoads) {
  const auto r = loadWorld(worldPath("museum.json"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const World& w = r.value();
  EXPECT_GE(w.paintings.size(), 30u);
  EXPECT_GE(w.tours.size(), 2u);
  EXPECT_EQ(w.tours.front().name, "main");
  EXPECT_EQ(w.findTour("")->name, "main");
  EXPECT_NE(w.findTour("corridor"), nullptr);
  EXPECT_EQ(w.findTour("nope"), nullptr);
  EXPECT_GE(w.visitors.size(), 2u);
  EXPECT_LE(w.visitors.size(), 3u);
  const auto [lo, hi] = w.bounds();
  EXPECT_NEAR(hi.x() - lo.x(), 20.0, 2.0);
  EXPECT_NEAR(hi.y() - lo.y(), 15.0, 2.0);
  int kinds[6] = {};
  for (const Obstacle& o : w.obstacles) ++kinds[int(o.kind)];
  EXPECT_GE(kinds[int(Obstacle::Kind::Pillar)], 2);
  EXPECT_GE(kinds[int(Obstacle::Kind::Pedestal)], 2);
  EXPECT_GE(kinds[int(Obstacle::Kind::Chair)], 2);
  EXPECT_GE(kinds[int(Obstacle::Kind::Table)], 1);
  EXPECT_GE(kinds[int(Obstacle::Kind::Easel)], 1);
}

TEST(WorldLoader, ShippedCorridorLoads) {
  const auto r = loadWorld(worldPath("corridor.json"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto [lo, hi] = r->bounds();
  EXPECT_NEAR(hi.x() - lo.x(), 20.0, 0.5);
  EXPECT_NEAR(hi.y() - lo.y(), 2.0, 0.2);
  EXPECT_GE(r->paintings.size(), 10u);
  ASSERT_FALSE(r->tours.empty());
}

TEST(WorldLoader, ShippedLoopLoads) {
  // The corridor loop of the map-revision benchmark: 17 x 10 m outside, 2 m wide.
  const auto r = loadWorld(worldPath("loop.json"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto [lo, hi] = r->bounds();
  EXPECT_NEAR(hi.x() - lo.x(), 17.0, 1e-9);
  EXPECT_NEAR(hi.y() - lo.y(), 10.0, 1e-9);
  EXPECT_GE(r->paintings.size(), 10u);
  ASSERT_NE(r->findTour("loop"), nullptr);
}

TEST(WorldLoader, MinimalWorldAndDefaults) {
  const auto r = parseWorld(kMinimal, "test.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->name, "test");
  EXPECT_DOUBLE_EQ(r->walls[0].height, 3.0);
  EXPECT_EQ(r->walls[0].texture, "plaster");
  EXPECT_TRUE(r->tours.empty());
  EXPECT_EQ(r->findTour(""), nullptr);
}

TEST(WorldLoader, ErrorsNameTheFileAndTheItem) {
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "a", "polyline": [[0,0],[1,0]]},
                                  {"id": "b", "polyline": [[0,0],[1,0]]},
                                  {"id": "c", "polyline": [[0,0],[1,0]]},
                                  {"id": "d", "polyline": [[0,0]]}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: walls[3]: polyline needs at least 2 points");
  EXPECT_EQ(errorOf(R"({"robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: missing \"walls\"");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "curator_start": [1, 0]})"),
            "test.json: missing \"robot_start\"");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]], "height": "tall"}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: walls[0]: \"height\" must be a number");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "paintings": [{"wall": "x"}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: paintings[0]: no wall with id \"x\"");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "obstacles": [{"kind": "sofa", "at": [1, 1]}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: obstacles[0]: unknown kind \"sofa\" (expected pillar, pedestal, chair, "
            "table, easel or box)");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "tours": [{"name": "t", "waypoints": [{"at": [1, 1]}, {"at": [1]}]}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: tours[0]: waypoints[1]: at: a point must be [x, y] in metres");
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]], "texture": "velvet"}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: walls[0]: unknown texture \"velvet\"");
  EXPECT_EQ(errorOf("[1, 2]"), "test.json: the top level must be an object");
  EXPECT_EQ(errorOf("{\"walls\": [").rfind("test.json: invalid JSON at byte", 0), 0u);
  const auto missing = loadWorld("/nonexistent/dir/museum.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message.rfind("museum.json: cannot open file", 0), 0u);
}

TEST(WorldLoader, PaintingsMustFitTheirWall) {
  EXPECT_EQ(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "paintings": [{"wall": "w", "segment": 1}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})"),
            "test.json: paintings[0]: \"segment\" must be an integer in [0, 0]");
  EXPECT_NE(errorOf(R"({"walls": [{"id": "w", "polyline": [[0,0],[4,0]]}],
                       "paintings": [{"wall": "w", "offset": 3.5, "width": 1}],
                       "robot_start": {"x": 0, "y": 0}, "curator_start": [1, 0]})")
                .find("paintings[0]: does not fit"),
            std::string::npos);
}

TEST(WorldLoader, RandomMutationsNeverCrash) {
  const std::string original = readText(worldPath("museum.json"));
  ASSERT_FALSE(original.empty());
  std::mt19937_64 rng(7);
  int failures = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = original;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t pos = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[pos] = char(rng() % 256);
          break;
        case 1:
          text.erase(pos, 1 + rng() % 8);
          break;
        case 2:
          text.insert(pos, 1, "{}[],:\"-0e9x"[rng() % 12]);
          break;
        default:
          text.resize(pos);
          break;
      }
      if (text.empty()) text = "{";
    }
    const auto r = parseWorld(text, "museum.json");
    if (!r.ok()) {
      ++failures;
      EXPECT_EQ(r.error().message.rfind("museum.json: ", 0), 0u) << r.error().message;
    }
  }
  EXPECT_GT(failures, 100);
}
