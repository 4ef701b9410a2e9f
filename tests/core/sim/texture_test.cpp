#include <gtest/gtest.h>

#include "core/sim/texture.h"
#include "sim_test_util.h"

using namespace cicerone;
using namespace cicerone::sim;
using namespace cicerone::sim::testing;

TEST(Texture, MaterialsAreDeterministicAndDistinct) {
  for (const char* m : {"plaster", "brick", "stone", "wood", "marble"}) {
    EXPECT_EQ(sampleMaterial(m, 1.234, 0.567), sampleMaterial(m, 1.234, 0.567)) << m;
  }
  EXPECT_EQ(sampleMaterial("#12ab3F", 0.0, 0.0), 0x12ab3fu);
  EXPECT_NE(sampleMaterial("brick", 0.1, 0.03), sampleMaterial("plaster", 0.1, 0.03));
  // Brick has mortar joints: some samples along a course are much lighter than the bricks.
  int light = 0;
  for (int i = 0; i < 200; ++i) {
    const unsigned c = sampleMaterial("brick", i * 0.005, 0.005);
    light += ((c >> 16) & 0xff) > 180 && ((c >> 8) & 0xff) > 170;
  }
  EXPECT_GT(light, 150);  // v = 5 mm lies in the horizontal joint
}

TEST(Texture, WallSegmentTextureHasSizeAndPaintings) {
  auto r = loadWorld(worldPath("corridor.json"));
  ASSERT_TRUE(r.ok());
  const World& w = r.value();
  const sensors::RgbImage img = renderWallSegmentTexture(w, w.walls[0], 1, 50.0);
  EXPECT_EQ(img.width, 1000);  // 20 m at 50 px/m
  EXPECT_EQ(img.height, 150);  // 3 m
  const sensors::RgbImage again = renderWallSegmentTexture(w, w.walls[0], 1, 50.0);
  EXPECT_EQ(img.pixels, again.pixels);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_texture_corridor_north.ppm", img);
  // The first painting on segment 1 changes the wall where it hangs.
  const Painting* p = nullptr;
  for (const Painting& q : w.paintings) {
    if (q.segment == 1 && !p) p = &q;
  }
  ASSERT_NE(p, nullptr);
  const int y = int((w.walls[0].height - p->bottom - 0.5 * p->height) * 50.0);
  const int x = int((p->offset + 0.5 * p->width) * 50.0);
  const unsigned plaster = sampleMaterial("plaster", x / 50.0, 1.5);
  const std::uint8_t* px = img.row(y) + 3 * x;
  const int diff = std::abs(px[0] - int(plaster >> 16)) +
                   std::abs(px[1] - int((plaster >> 8) & 0xff)) +
                   std::abs(px[2] - int(plaster & 0xff));
  EXPECT_GT(diff, 30);
  EXPECT_TRUE(renderWallSegmentTexture(w, w.walls[0], 9, 50.0).pixels.empty());
}

TEST(Texture, WritesArtifactsOfEveryMaterialAndStyle) {
  // A sample board, looked at by hand: materials in a row, then one painting of each style.
  World w;
  Wall wall;
  wall.id = "board";
  wall.polyline = {{0, 0}, {10, 0}};
  wall.height = 2.0;
  wall.texture = "plaster";
  w.walls.push_back(wall);
  const char* styles[] = {"landscape", "portrait", "abstract", "seascape"};
  for (int i = 0; i < 8; ++i) {
    Painting p;
    p.wall_id = "board";
    p.offset = 0.3 + i * 1.2;
    p.width = 1.0;
    p.height = i % 4 == 1 ? 1.2 : 0.8;
    p.bottom = 0.4;
    p.style = styles[i % 4];
    p.seed = unsigned(17 + i * 5);
    w.paintings.push_back(p);
  }
  const auto img = renderWallSegmentTexture(w, w.walls[0], 0, 60.0);
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_texture_paintings.ppm", img);
  sensors::RgbImage mats(5 * 120, 120);
  const char* names[] = {"plaster", "brick", "stone", "wood", "marble"};
  for (int m = 0; m < 5; ++m) {
    for (int y = 0; y < 120; ++y) {
      for (int x = 0; x < 120; ++x) {
        const unsigned c = sampleMaterial(names[m], x / 60.0, (120 - y) / 60.0);
        std::uint8_t* p = mats.row(y) + 3 * (m * 120 + x);
        p[0] = std::uint8_t(c >> 16);
        p[1] = std::uint8_t(c >> 8);
        p[2] = std::uint8_t(c);
      }
    }
  }
  writePpm(std::string(CICERONE_ARTIFACTS_DIR) + "/sim_texture_materials.ppm", mats);
  SUCCEED();
}
