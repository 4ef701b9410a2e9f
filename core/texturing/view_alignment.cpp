#include "core/texturing/view_alignment.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/texturing/grid_view.h"

namespace cicerone::texturing {
namespace {

constexpr double kCoarseSearch = kMaxShiftCorrection;  // m either way
constexpr double kFineSearch = 0.012;    // m either way around the coarse solution
constexpr double kTile = 0.25;           // m: the fine level measures each overlap in tiles about this big
constexpr double kPeakSeparation = 0.02;  // m
constexpr double kMinOverlap = 0.1;      // m² two views must share to be compared
constexpr double kMinTemplate = 0.1;     // m, the template's smaller side
const std::vector<int> kGaps{1, 2, 4, 8, 16};  // each view against these neighbours in order along the face
constexpr double kSigmaTexels = 0.3;     // a measurement's standard deviation, in its grid's texels
constexpr double kRejectTexels = 1.0;    // residual beyond which a measurement is an outlier

/// Face point (m) of the centre of texel rectangle `t` of `grid`, moved by half a shift s (texels).
Eigen::Vector2d centreOf(const cv::Rect& t, const WallFace& grid, const Eigen::Vector2d& s) {
  return {(t.x + 0.5 * t.width + 0.5 * s.x()) * grid.su, (t.y + 0.5 * t.height + 0.5 * s.y()) * grid.sv};
}

/// A measured shift of b's content against a's at face point q, as a measurement of the views'
/// corrections (linearised about `views`).
CorrectionMeasurement pairMeasurement(const std::vector<FaceView>& views, const WallFace& face, int a, int b,
                                      const Eigen::Vector2d& q, const Eigen::Vector2d& shift, double sigma) {
  CorrectionMeasurement m;
  m.a = a;
  m.b = b;
  m.Ja = contentMotionJacobian(views[size_t(a)], face, q);
  m.Jb = contentMotionJacobian(views[size_t(b)], face, q);
  m.value = shift;
  m.sigma = sigma;
  return m;
}

}  // namespace

ViewAlignment alignViews(const modeling::FloorPlan& plan, const WallFace& face, const std::vector<FaceView>& views,
                         const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                         const std::vector<CornerLine>& anchors) {
  const int n = int(views.size());
  ViewAlignment out;
  out.corrections.assign(size_t(n), ViewCorrection{});
  out.offsets.assign(size_t(n), Eigen::Vector2d::Zero());
  if (n < 2) return out;
  const modeling::Wall& wall = plan.walls[size_t(face.wall_index)];
  const WallFace coarse = WallFace::make(wall, face.wall_index, face.side, options.overlap_metres_per_pixel);
  const WallFace fine = WallFace::make(wall, face.wall_index, face.side,
                                       std::min(2.0 * options.metres_per_pixel, options.overlap_metres_per_pixel));
  const Eigen::Vector2d coarse_texel(coarse.su, coarse.sv), fine_texel(fine.su, fine.sv);

  auto solve = [&](std::vector<CorrectionMeasurement> measured, const std::vector<FaceView>& moved,
                   const std::vector<ViewCorrection>& so_far, double reject) {
    return solvePlacement(std::move(measured), face, views, moved, so_far, anchors, reject);
  };

  // Candidate pairs: each view with a few neighbours in order along the face.
  const auto pairs = overlappingNeighbours(views, face, kMinOverlap, kGaps);
  if (pairs.empty() && anchors.size() < 2) return out;
  const std::vector<ViewCorrection> none(static_cast<size_t>(n));

  // Coarse: the whole pose error's range on the overlap grid, one shift per overlap.
  std::vector<CorrectionMeasurement> coarse_shifts;
  {
    const auto grid = gridViews(plan, coarse, views, frames, options, none);
    const int radius = int(std::ceil(kCoarseSearch / coarse.su));
    const int min_side = int(std::ceil(kMinTemplate / coarse.su));
    const int separation = int(std::ceil(kPeakSeparation / coarse.su));
    for (const auto& [a, b] : pairs) {
      if (!grid[size_t(a)] || !grid[size_t(b)]) continue;
      const cv::Rect t = templateRegion(*grid[size_t(a)], *grid[size_t(b)], radius);
      if (auto s = measureShift(*grid[size_t(a)], *grid[size_t(b)], t, {0.0, 0.0}, radius, min_side, separation))
        coarse_shifts.push_back(pairMeasurement(views, face, a, b, centreOf(t, coarse, *s), s->cwiseProduct(coarse_texel),
                                                kSigmaTexels * coarse.su));
    }
  }
  if (coarse_shifts.empty() && anchors.size() < 2) return out;
  auto [coarse_solution, coarse_solved] = solve(coarse_shifts, views, none, kRejectTexels * coarse.su);
  keepBelievable(coarse_solution);
  std::vector<std::pair<int, int>> kept;
  for (size_t i = 0; i < coarse_shifts.size(); ++i)
    if (coarse_solved[i].inlier) kept.emplace_back(coarse_shifts[i].a, coarse_shifts[i].b);

  // Fine: the views where the coarse solution put them, each overlap measured in tiles, so that
  // the shift's change across it shows the scale and yaw errors.
  std::vector<FaceView> moved = views;
  for (int k = 0; k < n; ++k) correctView(moved[size_t(k)], face, coarse_solution[size_t(k)]);
  std::vector<CorrectionMeasurement> shifts;
  {
    const auto grid = gridViews(plan, fine, views, frames, options, coarse_solution);
    const int radius = std::max(2, int(std::ceil(kFineSearch / fine.su)));
    const int min_side = int(std::ceil(kMinTemplate / fine.su));
    const int tile = int(std::lround(kTile / fine.su));
    const int separation = radius;  // the coarse level chose the peak; here only its sub-texel place
    for (const auto& [a, b] : kept) {
      if (!grid[size_t(a)] || !grid[size_t(b)]) continue;
      const cv::Rect t = templateRegion(*grid[size_t(a)], *grid[size_t(b)], radius);
      if (t.width < min_side || t.height < min_side) continue;
      for (const cv::Rect& part : tilesOf(t, tile))
        if (auto s = measureShift(*grid[size_t(a)], *grid[size_t(b)], part, {0.0, 0.0}, radius, min_side, separation))
          shifts.push_back(pairMeasurement(moved, face, a, b, centreOf(part, fine, *s), s->cwiseProduct(fine_texel),
                                           kSigmaTexels * fine.su));
    }
  }
  auto [solution, solved] = solve(shifts, moved, coarse_solution, kRejectTexels * fine.su);
  keepBelievable(solution);
  return summarisePlacement(face, views, solution, solved, int(coarse_shifts.size()));
}

}  // namespace cicerone::texturing
