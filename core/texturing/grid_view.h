#pragma once
// Internal to core/texturing: a view rectified onto a face's grid and high-passed, and the
// sub-texel shift between two such views: what the refinement and the misregistration
// measure overlaps with.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "core/modeling/floor_plan.h"
#include "core/texturing/face_views.h"
#include "core/texturing/texture_plan.h"
#include "core/texturing/view_correction.h"

namespace cicerone::texturing {

/// A view rectified onto a grid, high-passed (normalised convolution, so the image border makes
/// no edge), zero where the view does not reach.
struct GridView {
  cv::Rect rect;
  cv::Mat detail;  ///< CV_32F
  cv::Mat valid;   ///< CV_8U
};

/// Each view (corrected by its correction) on `grid`; nullopt where it does not reach it.
std::vector<std::optional<GridView>> gridViews(const modeling::FloorPlan& plan, const WallFace& grid,
                                               const std::vector<FaceView>& views,
                                               const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                                               const std::vector<ViewCorrection>& corrections);

/// Where two views overlap, inside a margin for the search: the template region (grid texels).
cv::Rect templateRegion(const GridView& a, const GridView& b, int margin);

/// How a shift search ended.
enum class ShiftFound { kPeak, kAtEdge, kUnmeasurable };

struct ShiftSearch {
  ShiftFound found = ShiftFound::kUnmeasurable;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  ///< texels, with kPeak
};

/// The shift s (texels) with b's content at p in template `t` matching a's at p + s, searched
/// within `radius` of `guess`. kUnmeasurable: the template is too small or textureless, the
/// window leaves a, or the peak is weak or ambiguous (a second one within kMinPeakMargin beyond
/// `separation`); kAtEdge: the best match lies on the window's edge (the shift is larger).
ShiftSearch searchShift(const GridView& a, const GridView& b, const cv::Rect& t, const Eigen::Vector2d& guess,
                        int radius, int min_side, int separation);

/// searchShift's peak, nullopt otherwise.
std::optional<Eigen::Vector2d> measureShift(const GridView& a, const GridView& b, const cv::Rect& t,
                                            const Eigen::Vector2d& guess, int radius, int min_side, int separation);

/// The pairs of views worth comparing: each view with its `gaps`-th neighbours in order along
/// the face, when their rectangles share at least `min_overlap` m².
std::vector<std::pair<int, int>> overlappingNeighbours(const std::vector<FaceView>& views, const WallFace& face,
                                                       double min_overlap, const std::vector<int>& gaps);

/// The sub-rectangles of about `tile` texels that cover `t` (one when it is smaller).
std::vector<cv::Rect> tilesOf(const cv::Rect& t, int tile);

}  // namespace cicerone::texturing
