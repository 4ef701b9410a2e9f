#include "core/texturing/misregistration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/texturing/grid_view.h"

namespace cicerone::texturing {
namespace {

constexpr double kSearch = 0.03;       // m either way
constexpr double kSeparation = 0.02;   // m: a second peak beyond this makes a tile ambiguous
constexpr double kTile = 0.25;         // m
constexpr double kMinTemplate = 0.1;   // m
constexpr double kMinOverlap = 0.1;    // m²
const std::vector<int> kGaps{1, 2, 4};

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

PlacementCandidate measureMisregistration(const modeling::FloorPlan& plan, const WallFace& face,
                                          const std::vector<FaceView>& views,
                                          const std::vector<ViewCorrection>& corrections,
                                          const std::vector<Eigen::Vector2d>& offsets,
                                          const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                                          const std::vector<double>& feature_residuals,
                                          const std::vector<CornerLine>& corners) {
  PlacementCandidate out;
  const WallFace grid = WallFace::make(plan.walls[size_t(face.wall_index)], face.wall_index, face.side,
                                       std::min(2.0 * options.metres_per_pixel, options.overlap_metres_per_pixel));
  std::vector<FaceView> placed = views;
  for (size_t k = 0; k < views.size(); ++k) correctView(placed[k], face, corrections[k]);
  const auto pairs = overlappingNeighbours(placed, face, kMinOverlap, kGaps);
  std::vector<double> residuals;
  if (!pairs.empty()) {
    const auto rectified = gridViews(plan, grid, views, frames, options, corrections);
    const int radius = int(std::ceil(kSearch / grid.su));
    const int min_side = int(std::ceil(kMinTemplate / grid.su));
    const int separation = int(std::ceil(kSeparation / grid.su));
    const int tile = int(std::lround(kTile / grid.su));
    for (const auto& [a, b] : pairs) {
      if (!rectified[size_t(a)] || !rectified[size_t(b)]) continue;
      const GridView &ga = *rectified[size_t(a)], &gb = *rectified[size_t(b)];
      const cv::Rect t = templateRegion(ga, gb, radius);
      if (t.width < min_side || t.height < min_side) continue;
      for (const cv::Rect& part : tilesOf(t, tile)) {
        const ShiftSearch s = searchShift(ga, gb, part, {0.0, 0.0}, radius, min_side, separation);
        if (s.found == ShiftFound::kPeak)
          residuals.push_back(std::hypot(s.shift.x() * grid.su, s.shift.y() * grid.sv));
        else if (s.found == ShiftFound::kAtEdge)
          residuals.push_back(kSearch);
      }
    }
  }
  std::vector<double> corner_offsets;
  for (const auto& c : corners) corner_offsets.push_back(std::abs(c.u - (c.end == 0 ? 0.0 : face.length)));
  out.overlap_tiles = int(residuals.size());
  out.overlap_residual = median(residuals);
  out.feature_points = int(feature_residuals.size());
  out.feature_residual = median(feature_residuals);
  out.corner_count = int(corner_offsets.size());
  out.corner_residual = median(corner_offsets);
  double sum = 0.0;
  int parts = 0;
  for (const double part : {out.overlap_residual, out.feature_residual, out.corner_residual})
    if (std::isfinite(part)) sum += part * part, ++parts;
  out.misregistration = parts > 0 ? std::sqrt(sum) : std::numeric_limits<double>::quiet_NaN();
  double moved = 0.0;
  for (const auto& o : offsets) moved += o.squaredNorm();
  out.departure = std::sqrt(moved / double(std::max<size_t>(1, offsets.size())));
  out.score = std::hypot(out.misregistration / options.choice_image_sigma, out.departure / options.choice_pose_sigma);
  return out;
}

}  // namespace cicerone::texturing
