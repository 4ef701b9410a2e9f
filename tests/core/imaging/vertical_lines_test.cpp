#include "core/imaging/vertical_lines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cicerone::imaging {
namespace {

// Grey levels by area: pixel x covers [x - 0.5, x + 0.5]; the share of it right of an edge at
// `edge` takes the brighter level. Edges at sub-pixel positions, exactly as a camera sees them.
double coverageRightOf(double edge, int x) { return std::clamp(x + 0.5 - edge, 0.0, 1.0); }

struct Scene {
  GrayImage image;
  std::vector<double> verticalEdges;
};

// A dark wall with a bright picture from x = 120.3 to 260.7 (rows 40-230), a door edge at
// 410.25 over the full height, a horizontal shelf edge and a 20° slanted edge that are not
// vertical lines.
Scene scene() {
  const int w = 480, h = 300;
  Scene s{{w, h, std::vector<std::uint8_t>(std::size_t(w) * h)}, {120.3, 260.7, 410.25}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double g = 50.0;
      if (y >= 40 && y <= 230) g += 150.0 * (coverageRightOf(120.3, x) - coverageRightOf(260.7, x));
      g += 90.0 * coverageRightOf(410.25, x);
      if (y >= 260 && x < 100) g = 180.0;                       // a shelf: horizontal edge
      const double slant = x - 280 - std::tan(0.35) * (h - y);  // a band 20° off vertical
      if (y >= 100 && slant > 0 && slant < 40) g = 140.0;
      s.image.pixels[std::size_t(y) * w + x] = std::uint8_t(std::lround(g));
    }
  return s;
}

TEST(VerticalLines, FindsTheVerticalEdgesToASubPixel) {
  const Scene s = scene();
  const auto lines = findVerticalLines(s.image);
  ASSERT_EQ(lines.size(), s.verticalEdges.size());
  std::vector<double> xs;
  for (const auto& l : lines) xs.push_back(l.x);
  std::sort(xs.begin(), xs.end());
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(xs[i], s.verticalEdges[i], 0.5);
  // Strongest first: the door edge spans the full height.
  EXPECT_NEAR(lines.front().x, 410.25, 0.5);
  EXPECT_GT(lines.front().length, 0.9 * 300);
  EXPECT_LT(lines.front().yTop, 10);
}

TEST(VerticalLines, APlainImageHasNone) {
  const GrayImage plain{200, 100, std::vector<std::uint8_t>(200 * 100, 77)};
  EXPECT_TRUE(findVerticalLines(plain).empty());
  EXPECT_TRUE(findVerticalLines(GrayImage{}).empty());
}

}  // namespace
}  // namespace cicerone::imaging
