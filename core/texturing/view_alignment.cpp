#include "core/texturing/view_alignment.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "core/texturing/offset_solver.h"
#include "core/texturing/rectification.h"

namespace cicerone::texturing {
namespace {

constexpr double kCoarseSearch = 0.12;   // m either way: about 3 sigma of SLAM's 4.3 cm
constexpr double kFineSearch = 0.012;    // m either way around the coarse estimate
constexpr double kHighPassSigma = 0.02;  // m: takes away shading that differs per view, keeps texture
constexpr double kMinContrast = 2.0;     // grey levels (std of the high-passed template): below, textureless
constexpr double kMinPeak = 0.7;         // NCC
/// A second peak this close to the best (NCC) beyond kPeakSeparation makes the shift ambiguous
/// (tiles, a checkerboard, wood grain): no measurement.
constexpr double kMinPeakMargin = 0.1;
constexpr double kPeakSeparation = 0.02;  // m
constexpr double kMinOverlap = 0.1;      // m² two views must share to be compared
constexpr double kMinTemplate = 0.1;     // m, the template's smaller side
constexpr int kGaps[] = {1, 2, 4, 8, 16};  // each view against these neighbours in order along the face
constexpr double kSigmaTexels = 0.3;     // a measurement's standard deviation, in its grid's texels
constexpr double kRejectTexels = 1.0;    // residual beyond which a measurement is an outlier
constexpr double kPriorSigma = 0.05;     // m: the pose's own error, weak next to the measurements
constexpr double kAnchorSigma = 0.003;   // m: a corner line's place along the wall (bench: 1 mm median)

/// A view rectified onto a grid, high-passed (normalised convolution, so the image border makes
/// no edge), zero where the view does not reach.
struct GridView {
  cv::Rect rect;
  cv::Mat detail;  ///< CV_32F
  cv::Mat valid;   ///< CV_8U
};

std::optional<GridView> gridView(const modeling::FloorPlan& plan, const WallFace& grid, const PosedFrame& frame,
                                 int index, const TexturingOptions& options) {
  const auto v = viewOfFace(grid, plan, frame, index, options);
  if (!v) return std::nullopt;
  GridView g;
  g.rect = cv::Rect(v->j0, v->i0, v->j1 - v->j0, v->i1 - v->i0);
  cv::Mat grey;
  cv::cvtColor(rectify(*v, *frame.frame.image), grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(grey, CV_32F);
  g.valid = cv::Mat::zeros(g.rect.size(), CV_8U);
  for (int i = v->i0; i < v->i1; ++i)
    for (int j = v->j0; j < v->j1; ++j) {
      bool seen = false;
      if (viewWeight(*v, grid, j, i, options.min_cos, seen) > 0.0) g.valid.at<std::uint8_t>(i - v->i0, j - v->j0) = 1;
    }
  cv::erode(g.valid, g.valid, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));  // bilinear edge texels
  cv::Mat mask, blurred, weight;
  g.valid.convertTo(mask, CV_32F);
  const double sigma = kHighPassSigma / grid.su;
  cv::GaussianBlur(grey.mul(mask), blurred, {}, sigma);
  cv::GaussianBlur(mask, weight, {}, sigma);
  g.detail = grey - blurred / cv::max(weight, 1e-3);
  g.detail.setTo(0, g.valid == 0);
  return g;
}

double parabola(double l, double c, double r) {
  const double den = l - 2.0 * c + r;
  return std::abs(den) < 1e-12 ? 0.0 : std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
}

/// The shift s (texels) with b's content at p matching a's at p + s, searched within `radius`
/// of `guess`; nullopt when the overlap is too small or textureless, or the peak weak or at
/// the window's edge.
std::optional<Eigen::Vector2d> measureShift(const GridView& a, const GridView& b, const Eigen::Vector2d& guess,
                                            int radius, int min_side, int separation) {
  const cv::Rect r = a.rect & b.rect;
  if (r.area() == 0) return std::nullopt;
  const cv::Mat both = a.valid(r - a.rect.tl()) & b.valid(r - b.rect.tl());
  const cv::Rect box = cv::boundingRect(both) + r.tl();
  const cv::Point g(int(std::lround(guess.x())), int(std::lround(guess.y())));
  const int mx = radius + std::abs(g.x), my = radius + std::abs(g.y);
  const cv::Rect t(box.x + mx, box.y + my, box.width - 2 * mx, box.height - 2 * my);
  if (t.width < min_side || t.height < min_side) return std::nullopt;
  const cv::Mat templ = b.detail(t - b.rect.tl());
  cv::Scalar mean, stddev;
  cv::meanStdDev(templ, mean, stddev, b.valid(t - b.rect.tl()));
  if (stddev[0] < kMinContrast) return std::nullopt;
  const cv::Rect s(t.x + g.x - radius, t.y + g.y - radius, t.width + 2 * radius, t.height + 2 * radius);
  cv::Mat score;
  cv::matchTemplate(a.detail(s - a.rect.tl()), templ, score, cv::TM_CCOEFF_NORMED);
  double peak;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
  if (peak < kMinPeak || at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) return std::nullopt;
  cv::Mat others = score.clone();
  cv::rectangle(others, cv::Rect(at.x - separation, at.y - separation, 2 * separation + 1, 2 * separation + 1),
                cv::Scalar(-1.0), cv::FILLED);
  double second;
  cv::minMaxLoc(others, nullptr, &second);
  if (second > peak - kMinPeakMargin) return std::nullopt;
  const double dx = parabola(score.at<float>(at.y, at.x - 1), peak, score.at<float>(at.y, at.x + 1));
  const double dy = parabola(score.at<float>(at.y - 1, at.x), peak, score.at<float>(at.y + 1, at.x));
  return Eigen::Vector2d(g.x - radius + at.x + dx, g.y - radius + at.y + dy);
}

std::vector<std::optional<GridView>> gridViews(const modeling::FloorPlan& plan, const WallFace& grid,
                                               const std::vector<FaceView>& views,
                                               const std::vector<PosedFrame>& frames, const TexturingOptions& options) {
  std::vector<std::optional<GridView>> out;
  for (const auto& v : views) out.push_back(gridView(plan, grid, frames[size_t(v.frame)], v.frame, options));
  return out;
}

}  // namespace

void shiftView(FaceView& view, const WallFace& face, const Eigen::Vector2d& offset) {
  Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
  T(0, 2) = -offset.x() / face.su;
  T(1, 2) = -offset.y() / face.sv;
  view.H = view.H * T;
}

ViewAlignment alignViews(const modeling::FloorPlan& plan, const WallFace& face, const std::vector<FaceView>& views,
                         const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                         const std::vector<CornerLine>& anchors) {
  const int n = int(views.size());
  ViewAlignment out;
  out.offsets.assign(size_t(n), Eigen::Vector2d::Zero());
  if (n < 2) return out;
  // The plan is one more node, held at zero; each corner line measures its view against it.
  const int plan_node = n;
  std::vector<PairShift> anchor_shifts;
  if (anchors.size() >= 2) {
    for (const auto& c : anchors)
      for (int k = 0; k < n; ++k)
        if (views[size_t(k)].frame == c.frame) {
          const double end_u = c.end == 0 ? 0.0 : face.length;
          // A line found d beyond the end: the view's content is displaced by d, and its
          // correction is -d (see shiftView).
          anchor_shifts.push_back({plan_node, k, {end_u - c.u, 0.0}, kAnchorSigma, true, true});
        }
  }
  auto solve = [&](std::vector<PairShift> measured, double reject) {
    measured.insert(measured.end(), anchor_shifts.begin(), anchor_shifts.end());
    std::vector<Eigen::Vector2d> offsets = solveOffsets(n + 1, measured, std::vector<Eigen::Vector2d>(size_t(n + 1), Eigen::Vector2d::Zero()),
                                                        kPriorSigma, reject, plan_node);
    offsets.pop_back();
    return std::pair{offsets, measured};
  };
  const modeling::Wall& wall = plan.walls[size_t(face.wall_index)];
  const WallFace coarse = WallFace::make(wall, face.wall_index, face.side, options.overlap_metres_per_pixel);
  const WallFace fine = WallFace::make(wall, face.wall_index, face.side,
                                       std::min(2.0 * options.metres_per_pixel, options.overlap_metres_per_pixel));
  const Eigen::Vector2d coarse_texel(coarse.su, coarse.sv), fine_texel(fine.su, fine.sv);

  // Candidate pairs: each view with a few neighbours in order along the face.
  std::vector<int> order(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) order[size_t(k)] = k;
  std::sort(order.begin(), order.end(),
            [&](int p, int q) { return views[size_t(p)].j0 + views[size_t(p)].j1 < views[size_t(q)].j0 + views[size_t(q)].j1; });
  const double min_overlap = kMinOverlap / (face.su * face.sv);
  std::vector<std::pair<int, int>> pairs;
  for (int p = 0; p < n; ++p)
    for (const int gap : kGaps) {
      if (p + gap >= n) break;
      const FaceView &a = views[size_t(order[size_t(p)])], &b = views[size_t(order[size_t(p + gap)])];
      const cv::Rect r = cv::Rect(a.j0, a.i0, a.j1 - a.j0, a.i1 - a.i0) & cv::Rect(b.j0, b.i0, b.j1 - b.j0, b.i1 - b.i0);
      if (r.area() >= min_overlap) pairs.emplace_back(order[size_t(p)], order[size_t(p + gap)]);
    }
  if (pairs.empty() && anchor_shifts.empty()) return out;

  // Coarse: the whole pose error's range on the overlap grid.
  std::vector<PairShift> coarse_shifts;
  {
    const auto grid = gridViews(plan, coarse, views, frames, options);
    const int radius = int(std::ceil(kCoarseSearch / coarse.su));
    const int min_side = int(std::ceil(kMinTemplate / coarse.su));
    const int separation = int(std::ceil(kPeakSeparation / coarse.su));
    for (const auto& [a, b] : pairs) {
      if (!grid[size_t(a)] || !grid[size_t(b)]) continue;
      if (auto s = measureShift(*grid[size_t(a)], *grid[size_t(b)], {0.0, 0.0}, radius, min_side, separation))
        coarse_shifts.push_back({a, b, s->cwiseProduct(coarse_texel), kSigmaTexels * coarse.su});
    }
  }
  if (coarse_shifts.empty() && anchor_shifts.empty()) return out;
  const auto [coarse_offsets, coarse_solved] = solve(coarse_shifts, kRejectTexels * coarse.su);
  for (size_t i = 0; i < coarse_shifts.size(); ++i) coarse_shifts[i].inlier = coarse_solved[i].inlier;

  // Fine: around the coarse solution; a pair the fine level cannot measure keeps its coarse shift.
  std::vector<PairShift> shifts;
  {
    const auto grid = gridViews(plan, fine, views, frames, options);
    const int radius = std::max(2, int(std::ceil(kFineSearch / fine.su)));
    const int min_side = int(std::ceil(kMinTemplate / fine.su));
    const int separation = radius;  // the coarse level chose the peak; here only its sub-texel place
    for (const auto& c : coarse_shifts) {
      if (!c.inlier) continue;
      const Eigen::Vector2d guess = (coarse_offsets[size_t(c.b)] - coarse_offsets[size_t(c.a)]).cwiseQuotient(fine_texel);
      std::optional<Eigen::Vector2d> s;
      if (grid[size_t(c.a)] && grid[size_t(c.b)]) s = measureShift(*grid[size_t(c.a)], *grid[size_t(c.b)], guess, radius, min_side, separation);
      shifts.push_back(s ? PairShift{c.a, c.b, s->cwiseProduct(fine_texel), kSigmaTexels * fine.su} : c);
    }
  }
  auto [offsets, solved] = solve(shifts, kRejectTexels * fine.su);
  out.offsets = std::move(offsets);
  std::vector<bool> moved(size_t(n + 1), false);
  for (const auto& s : solved) {
    if (!s.inlier) continue;
    if (s.a == plan_node) ++out.anchors; else ++out.measured_pairs;
    moved[size_t(s.a)] = moved[size_t(s.b)] = true;
  }
  moved.pop_back();
  out.rejected_pairs = int(coarse_shifts.size()) - out.measured_pairs;
  out.moved_views = int(std::count(moved.begin(), moved.end(), true));
  return out;
}

}  // namespace cicerone::texturing
