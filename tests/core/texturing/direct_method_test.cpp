#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/texturing/coverage.h"
#include "core/texturing/texture_plan.h"
#include "tests/core/texturing/synthetic_walls.h"

using namespace cicerone;
using namespace cicerone::texturing;
using namespace cicerone::texturing::testing;

namespace {

constexpr double kPi = std::numbers::pi;

double grey(const FaceTexture& f, int j, int i) { return f.image.row(i)[3 * j]; }

/// Where the texture crosses grey 125 between texels, against where the checkerboard's edges
/// are (texel coordinates: s / su - 0.5): the signed errors in texels, along rows (vertical
/// edges: along_u) and along columns (horizontal edges), away from the squares' corners.
std::vector<double> edgeErrors(const FaceTexture& f, double wall_height, bool along_u) {
  std::vector<double> errors;
  const double su = f.metres_per_pixel_u, sv = f.metres_per_pixel_v;
  auto nearCorner = [](double m) { return std::abs(m / 0.1 - std::round(m / 0.1)) < 0.2; };
  for (int i = 0; along_u && i < f.height(); i += 7) {
    const double z = wall_height - (i + 0.5) * sv;
    if (nearCorner(z)) continue;
    for (int j = 0; j + 1 < f.width(); ++j) {
      if (!f.texturedAt(j, i) || !f.texturedAt(j + 1, i)) continue;
      const double v0 = grey(f, j, i), v1 = grey(f, j + 1, i);
      if ((v0 - 125.0) * (v1 - 125.0) >= 0.0 || std::abs(v1 - v0) < 1.0) continue;
      const double crossing = j + (125.0 - v0) / (v1 - v0);
      const double edge = std::round((crossing + 0.5) * su / 0.1) * 0.1 / su - 0.5;
      errors.push_back(crossing - edge);
    }
  }
  for (int j = 0; !along_u && j < f.width(); j += 7) {
    if (nearCorner((j + 0.5) * su)) continue;
    for (int i = 0; i + 1 < f.height(); ++i) {
      if (!f.texturedAt(j, i) || !f.texturedAt(j, i + 1)) continue;
      const double v0 = grey(f, j, i), v1 = grey(f, j, i + 1);
      if ((v0 - 125.0) * (v1 - 125.0) >= 0.0 || std::abs(v1 - v0) < 1.0) continue;
      const double crossing = i + (125.0 - v0) / (v1 - v0);
      const double edge = (wall_height - std::round((wall_height - (crossing + 0.5) * sv) / 0.1) * 0.1) / sv - 0.5;
      errors.push_back(crossing - edge);
    }
  }
  return errors;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 1e9 : s / double(v.size());
}

double quantile(std::vector<double> v, double q) {
  for (auto& x : v) x = std::abs(x);
  std::sort(v.begin(), v.end());
  return v.empty() ? 1e9 : v[size_t(q * double(v.size() - 1))];
}

/// Share of the texels of columns [s0, s1] (m) and rows [z0, z1] (m) that are textured.
double texturedShare(const FaceTexture& f, double height, double s0, double s1, double z0, double z1) {
  int n = 0, t = 0;
  for (int i = 0; i < f.height(); ++i) {
    const double z = height - (i + 0.5) * f.metres_per_pixel_v;
    if (z < z0 || z > z1) continue;
    for (int j = 0; j < f.width(); ++j) {
      const double s = (j + 0.5) * f.metres_per_pixel_u;
      if (s < s0 || s > s1) continue;
      ++n;
      t += f.texturedAt(j, i);
    }
  }
  return n ? double(t) / n : 0.0;
}

}  // namespace

// A checkerboard wall seen square-on and obliquely by the ideal side camera: the rectified
// texture's edges lie where the board's edges are, to a fraction of a texel.
TEST(DirectMethod, CheckerboardWallRectifiesWithSubPixelError) {
  const std::vector<PatternedWall> walls{{wall(7, {0.0, 0.0}, {4.0, 0.0}, 2.5), checkerboard}};
  // Robot heading -x at y = -1.5: the camera looks +y at the wall's right face; one view turned
  // by 20 degrees to see it obliquely.
  const std::vector<PosedFrame> frames{render(walls, {2.0, -1.5, kPi}, 1.0, 8),
                                       render(walls, {2.9, -1.4, kPi + 0.35}, 1.0, 8)};
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto faces = texturePlan(planOf(walls), {frames[k]});
    ASSERT_EQ(faces.size(), 1u) << "only the face the camera looks at";
    const FaceTexture& f = faces.front();
    EXPECT_EQ(f.wall_id, 7);
    EXPECT_EQ(f.side, FaceSide::Right);
    EXPECT_EQ(f.method, "direct");
    EXPECT_EQ(f.width(), 2000);
    EXPECT_EQ(f.height(), 1250);
    for (const bool along_u : {true, false}) {
      const auto errors = edgeErrors(f, 2.5, along_u);
      ASSERT_GT(errors.size(), 300u);
      EXPECT_LT(std::abs(mean(errors)), 0.05) << "view " << k << (along_u ? " along" : " up") << " the wall";
      EXPECT_LT(quantile(errors, 0.5), 0.15) << "view " << k << (along_u ? " along" : " up") << " the wall";
      EXPECT_LT(quantile(errors, 0.95), 0.5) << "view " << k << (along_u ? " along" : " up") << " the wall";
    }
  }
}

// The same wall seen from its left side: the grid still runs from a to b, so the texture is
// the same board (the left face reads mirrored to a visitor there).
TEST(DirectMethod, LeftFaceUsesTheSameGrid) {
  const std::vector<PatternedWall> walls{{wall(3, {0.0, 0.0}, {4.0, 0.0}, 2.5), checkerboard}};
  const auto faces = texturePlan(planOf(walls), {render(walls, {2.0, 1.5, 0.0}, 1.0, 8)});
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(faces.front().side, FaceSide::Left);
  for (const bool along_u : {true, false}) {
    const auto errors = edgeErrors(faces.front(), 2.5, along_u);
    ASSERT_GT(errors.size(), 300u);
    EXPECT_LT(std::abs(mean(errors)), 0.05);
    EXPECT_LT(quantile(errors, 0.5), 0.15);
  }
}

// A short partition between the camera and the wall: the wall's texels behind it get nothing
// from this image (they would show the partition), the rest of the view is textured.
TEST(DirectMethod, WallBehindAnotherGetsNoTexelsFromThatImage) {
  const auto plain = [](double, double) { return 255.0; };
  const std::vector<PatternedWall> walls{{wall(1, {0.0, 0.0}, {4.0, 0.0}, 2.5), checkerboard},
                                         {wall(2, {1.0, -0.8}, {2.0, -0.8}, 2.5), plain}};
  // Camera at (2, -1.5) looking +y: it sees s in [1.04, 2.96] of wall 1, and the partition
  // hides s < 2 (rays through x in [1, 2] at y = -0.8).
  const auto faces = texturePlan(planOf(walls), {render(walls, {2.0, -1.5, kPi})});
  const auto back = std::find_if(faces.begin(), faces.end(), [](const FaceTexture& f) { return f.wall_id == 1; });
  ASSERT_NE(back, faces.end());
  EXPECT_EQ(texturedShare(*back, 2.5, 1.1, 1.97, 0.9, 1.5), 0.0);
  EXPECT_GT(texturedShare(*back, 2.5, 2.05, 2.9, 0.9, 1.5), 0.99);
  // Hidden texels were not seen either: coverage counts only what the camera could see.
  EXPECT_GT(back->coverage, 0.97);
  // The partition itself is textured (its right face, white).
  const auto front = std::find_if(faces.begin(), faces.end(), [](const FaceTexture& f) { return f.wall_id == 2; });
  ASSERT_NE(front, faces.end());
  EXPECT_EQ(front->side, FaceSide::Right);
}

// Two overlapping views, the second 30 % darker: exposure compensation finds the gain ratio
// 1 / 0.7 and the two halves of the texture come out equally bright; without it they do not.
TEST(DirectMethod, DarkenedImageGetsItsGainBack) {
  const std::vector<PatternedWall> walls{{wall(5, {0.0, 0.0}, {5.0, 0.0}, 2.5), checkerboard}};
  const std::vector<PosedFrame> frames{render(walls, {2.0, -1.5, kPi}), render(walls, {3.0, -1.5, kPi}, 0.7)};
  const auto plan = planOf(walls);
  const auto faces = texturePlan(plan, frames);
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  ASSERT_EQ(f.gains.size(), 2u);
  EXPECT_NEAR(f.gains[1] / f.gains[0], 1.0 / 0.7, 0.02);
  EXPECT_GT(f.quality, 0.95) << "NCC of the overlap: the same board in both";
  EXPECT_EQ(f.quality_pairs, 1);
  // Mean grey over whole squares seen by one image only (s in [1.1, 1.9] and [3.1, 3.9]).
  auto meanGrey = [&](const FaceTexture& t, double s0, double s1) {
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < t.height(); ++i) {
      const double z = 2.5 - (i + 0.5) * t.metres_per_pixel_v;
      if (z < 0.8 || z > 1.6) continue;
      for (int j = 0; j < t.width(); ++j) {
        const double s = (j + 0.5) * t.metres_per_pixel_u;
        if (s >= s0 && s < s1 && t.texturedAt(j, i)) sum += grey(t, j, i), ++n;
      }
    }
    return sum / std::max(1, n);
  };
  EXPECT_NEAR(meanGrey(f, 3.1, 3.9) / meanGrey(f, 1.1, 1.9), 1.0, 0.02);
  TexturingOptions off;
  off.exposure_compensation = false;
  const auto raw = texturePlan(plan, frames, off);
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_NEAR(meanGrey(raw.front(), 3.1, 3.9) / meanGrey(raw.front(), 1.1, 1.9), 0.7, 0.03);
}

// A wall of which the camera sees exactly the first half (its full height): half its area is
// textured, all that was seen is, and the untextured regions are the other half of its line.
TEST(Coverage, HalfSeenWallIsHalfTextured) {
  // From 3 m the camera sees +-1.92 m along the wall and z in [-0.24, 2.64]: all of 2.4 m.
  const std::vector<PatternedWall> walls{{wall(9, {0.0, 0.0}, {7.68, 0.0}, 2.4), checkerboard}};
  const auto plan = planOf(walls);
  const auto faces = texturePlan(plan, {render(walls, {1.92, -3.0, kPi})});
  ASSERT_EQ(faces.size(), 1u);
  const FaceTexture& f = faces.front();
  const double wall_area = 7.68 * 2.4;
  EXPECT_NEAR(f.textured_area / wall_area, 0.5, 0.02);
  EXPECT_NEAR(f.seen_area / wall_area, 0.5, 0.02);
  EXPECT_GT(f.coverage, 0.98);
  const auto missing = untexturedRegions(faces, plan);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].wall_id, 9);
  EXPECT_FALSE(missing[0].never_seen);
  EXPECT_NEAR(missing[0].from.x(), 3.84, 0.03);
  EXPECT_NEAR(missing[0].to.x(), 7.68, 1e-9);
  EXPECT_NEAR(missing[0].from.y(), 0.0, 1e-9);
}

// A wall no camera saw is reported whole, both faces; a camera behind every face textures none.
TEST(Coverage, UnseenWallIsReportedWhole) {
  const std::vector<PatternedWall> walls{{wall(1, {0.0, 0.0}, {4.0, 0.0}, 2.5), checkerboard},
                                         {wall(2, {10.0, 5.0}, {12.0, 5.0}, 2.5), checkerboard}};
  const auto plan = planOf(walls);
  const auto faces = texturePlan(plan, {render(walls, {2.0, -1.5, kPi})});
  ASSERT_EQ(faces.size(), 1u);
  const auto missing = untexturedRegions(faces, plan);
  const auto unseen = std::count_if(missing.begin(), missing.end(), [](const UntexturedRegion& r) {
    return r.wall_id == 2 && r.never_seen;
  });
  EXPECT_EQ(unseen, 2);
  // Looking away from every wall: nothing is textured.
  EXPECT_TRUE(texturePlan(plan, {render(walls, {2.0, -1.5, 0.0})}).empty());
}

// A white panel 0.8 m in front of the wall that the plan does not know (a pillar, a visitor):
// from five places 0.3 m apart it hides a different stretch each time, at most two of the
// images at any texel, so at every texel most images see the wall. The texture shows the board, not the panel; without the rejection
// of inconsistent images the panel is smeared over it.
TEST(DirectMethod, OccluderMissingFromThePlanIsNotPaintedOnTheWall) {
  const auto white = [](double, double) { return 255.0; };
  const std::vector<PatternedWall> scene{{wall(1, {0.0, 0.0}, {4.0, 0.0}, 2.5), checkerboard},
                                         {wall(99, {1.9, -0.7}, {2.1, -0.7}, 2.5), white}};
  const auto plan = planOf({scene[0]});
  std::vector<PosedFrame> frames;
  for (const double x : {1.4, 1.7, 2.0, 2.3, 2.6}) frames.push_back(render(scene, {x, -1.5, kPi}));
  // Texels that differ from the board by more than the gains can explain (10 %), away from
  // the squares' edges.
  auto ghostShare = [](const FaceTexture& f) {
    auto offEdge = [](double m) { return std::abs(m / 0.1 - std::round(m / 0.1)) > 0.1; };
    int n = 0, ghost = 0;
    for (int i = 0; i < f.height(); ++i) {
      const double z = 2.5 - (i + 0.5) * f.metres_per_pixel_v;
      for (int j = 0; j < f.width(); ++j) {
        const double s = (j + 0.5) * f.metres_per_pixel_u;
        if (!f.texturedAt(j, i) || !offEdge(s) || !offEdge(z)) continue;
        ++n;
        ghost += std::abs(grey(f, j, i) - checkerboard(s, z)) > 30.0;
      }
    }
    return double(ghost) / std::max(1, n);
  };
  const auto faces = texturePlan(plan, frames);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_LT(ghostShare(faces.front()), 0.001);
  TexturingOptions naive;
  naive.reject_occluders = false;
  const auto smeared = texturePlan(plan, frames, naive);
  ASSERT_EQ(smeared.size(), 1u);
  EXPECT_GT(ghostShare(smeared.front()), 0.05);
}
