#include "core/texturing/grid_view.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/texturing/rectification.h"

namespace cicerone::texturing {
namespace {

constexpr double kHighPassSigma = 0.02;  // m: takes away shading that differs per view, keeps texture
constexpr double kMinContrast = 2.0;     // grey levels (std of the high-passed template): below, textureless
constexpr double kMinPeak = 0.7;         // NCC
/// A second peak this close to the best (NCC) beyond the separation makes the shift ambiguous
/// (tiles, a checkerboard, wood grain): no measurement.
constexpr double kMinPeakMargin = 0.1;

std::optional<GridView> gridView(const modeling::FloorPlan& plan, const WallFace& grid, const PosedFrame& frame,
                                 int index, const TexturingOptions& options, const ViewCorrection& correction) {
  auto v = viewOfFace(grid, plan, frame, index, options);
  if (!v) return std::nullopt;
  correctView(*v, grid, correction);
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

}  // namespace

std::vector<std::optional<GridView>> gridViews(const modeling::FloorPlan& plan, const WallFace& grid,
                                               const std::vector<FaceView>& views,
                                               const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                                               const std::vector<ViewCorrection>& corrections) {
  std::vector<std::optional<GridView>> out;
  for (size_t k = 0; k < views.size(); ++k)
    out.push_back(gridView(plan, grid, frames[size_t(views[k].frame)], views[k].frame, options, corrections[k]));
  return out;
}

cv::Rect templateRegion(const GridView& a, const GridView& b, int margin) {
  const cv::Rect r = a.rect & b.rect;
  if (r.area() == 0) return {};
  const cv::Mat both = a.valid(r - a.rect.tl()) & b.valid(r - b.rect.tl());
  const cv::Rect box = cv::boundingRect(both) + r.tl();
  return {box.x + margin, box.y + margin, box.width - 2 * margin, box.height - 2 * margin};
}

ShiftSearch searchShift(const GridView& a, const GridView& b, const cv::Rect& t, const Eigen::Vector2d& guess,
                        int radius, int min_side, int separation) {
  ShiftSearch out;
  const cv::Point g(int(std::lround(guess.x())), int(std::lround(guess.y())));
  if (t.width < min_side || t.height < min_side) return out;
  const cv::Mat templ = b.detail(t - b.rect.tl());
  cv::Scalar mean, stddev;
  cv::meanStdDev(templ, mean, stddev, b.valid(t - b.rect.tl()));
  if (stddev[0] < kMinContrast) return out;
  const cv::Rect s(t.x + g.x - radius, t.y + g.y - radius, t.width + 2 * radius, t.height + 2 * radius);
  if ((s & a.rect) != s) return out;
  cv::Mat score;
  cv::matchTemplate(a.detail(s - a.rect.tl()), templ, score, cv::TM_CCOEFF_NORMED);
  double peak;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
  if (peak < kMinPeak) return out;
  if (at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) {
    out.found = ShiftFound::kAtEdge;
    return out;
  }
  cv::Mat others = score.clone();
  cv::rectangle(others, cv::Rect(at.x - separation, at.y - separation, 2 * separation + 1, 2 * separation + 1),
                cv::Scalar(-1.0), cv::FILLED);
  double second;
  cv::minMaxLoc(others, nullptr, &second);
  if (second > peak - kMinPeakMargin) return out;
  const double dx = parabola(score.at<float>(at.y, at.x - 1), peak, score.at<float>(at.y, at.x + 1));
  const double dy = parabola(score.at<float>(at.y - 1, at.x), peak, score.at<float>(at.y + 1, at.x));
  out.found = ShiftFound::kPeak;
  out.shift = Eigen::Vector2d(g.x - radius + at.x + dx, g.y - radius + at.y + dy);
  return out;
}

std::optional<Eigen::Vector2d> measureShift(const GridView& a, const GridView& b, const cv::Rect& t,
                                            const Eigen::Vector2d& guess, int radius, int min_side, int separation) {
  const ShiftSearch s = searchShift(a, b, t, guess, radius, min_side, separation);
  if (s.found != ShiftFound::kPeak) return std::nullopt;
  return s.shift;
}

std::vector<std::pair<int, int>> overlappingNeighbours(const std::vector<FaceView>& views, const WallFace& face,
                                                       double min_overlap, const std::vector<int>& gaps) {
  const int n = int(views.size());
  std::vector<int> order(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) order[size_t(k)] = k;
  std::sort(order.begin(), order.end(),
            [&](int p, int q) { return views[size_t(p)].j0 + views[size_t(p)].j1 < views[size_t(q)].j0 + views[size_t(q)].j1; });
  const double min_texels = min_overlap / (face.su * face.sv);
  std::vector<std::pair<int, int>> pairs;
  for (int p = 0; p < n; ++p)
    for (const int gap : gaps) {
      if (p + gap >= n) break;
      const FaceView &a = views[size_t(order[size_t(p)])], &b = views[size_t(order[size_t(p + gap)])];
      const cv::Rect r = cv::Rect(a.j0, a.i0, a.j1 - a.j0, a.i1 - a.i0) & cv::Rect(b.j0, b.i0, b.j1 - b.j0, b.i1 - b.i0);
      if (r.area() >= min_texels) pairs.emplace_back(order[size_t(p)], order[size_t(p + gap)]);
    }
  return pairs;
}

std::vector<cv::Rect> tilesOf(const cv::Rect& t, int tile) {
  std::vector<cv::Rect> out;
  const int nx = std::max(1, t.width / std::max(1, tile)), ny = std::max(1, t.height / std::max(1, tile));
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx) {
      const int x0 = t.x + tx * t.width / nx, x1 = t.x + (tx + 1) * t.width / nx;
      const int y0 = t.y + ty * t.height / ny, y1 = t.y + (ty + 1) * t.height / ny;
      out.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
  return out;
}

}  // namespace cicerone::texturing
