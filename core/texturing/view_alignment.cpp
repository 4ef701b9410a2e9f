#include "core/texturing/view_alignment.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "core/texturing/correction_solver.h"
#include "core/texturing/rectification.h"

namespace cicerone::texturing {
namespace {

constexpr double kCoarseSearch = 0.12;   // m either way: about 3 sigma of SLAM's 4.3 cm
constexpr double kFineSearch = 0.012;    // m either way around the coarse solution
constexpr double kTile = 0.25;           // m: the fine level measures each overlap in tiles about this big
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
/// The pose's own error, next to the measurements: along and away from the wall (m), yaw (rad).
/// A live SLAM tour's error in the museum: 1.2 cm rms per axis, 0.1 deg rms in yaw
/// (tests/bench/data/museum_tour_live_slam_error.csv). Along the wall the prior is weak: a common
/// error there is what the corner lines measure. The images alone cannot tell a common move
/// away from the wall (a scale of the whole face) from moves along it, so that prior is tight,
/// which keeps the face's scale where the poses put it; yaw is seen only in the keystone.
const Eigen::Vector3d kPriorSigma(0.1, 0.01, 0.003);
constexpr double kMaxYaw = 0.02;          // rad (1.1 deg): beyond, a correction is not believed
constexpr double kAnchorSigma = 0.003;   // m: a corner line's place along the wall (bench: 1 mm median)

/// A view rectified onto a grid, high-passed (normalised convolution, so the image border makes
/// no edge), zero where the view does not reach.
struct GridView {
  cv::Rect rect;
  cv::Mat detail;  ///< CV_32F
  cv::Mat valid;   ///< CV_8U
};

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

/// Where two views overlap, inside a margin for the search: the template region (grid texels).
cv::Rect templateRegion(const GridView& a, const GridView& b, int margin) {
  const cv::Rect r = a.rect & b.rect;
  if (r.area() == 0) return {};
  const cv::Mat both = a.valid(r - a.rect.tl()) & b.valid(r - b.rect.tl());
  const cv::Rect box = cv::boundingRect(both) + r.tl();
  return {box.x + margin, box.y + margin, box.width - 2 * margin, box.height - 2 * margin};
}

/// The shift s (texels) with b's content at p in template `t` matching a's at p + s, searched
/// within `radius` of `guess`; nullopt when the template is too small or textureless, or the
/// peak weak, at the window's edge or ambiguous.
std::optional<Eigen::Vector2d> measureShift(const GridView& a, const GridView& b, const cv::Rect& t,
                                            const Eigen::Vector2d& guess, int radius, int min_side, int separation) {
  const cv::Point g(int(std::lround(guess.x())), int(std::lround(guess.y())));
  if (t.width < min_side || t.height < min_side) return std::nullopt;
  const cv::Mat templ = b.detail(t - b.rect.tl());
  cv::Scalar mean, stddev;
  cv::meanStdDev(templ, mean, stddev, b.valid(t - b.rect.tl()));
  if (stddev[0] < kMinContrast) return std::nullopt;
  const cv::Rect s(t.x + g.x - radius, t.y + g.y - radius, t.width + 2 * radius, t.height + 2 * radius);
  if ((s & a.rect) != s) return std::nullopt;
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
                                               const std::vector<PosedFrame>& frames, const TexturingOptions& options,
                                               const std::vector<ViewCorrection>& corrections) {
  std::vector<std::optional<GridView>> out;
  for (size_t k = 0; k < views.size(); ++k)
    out.push_back(gridView(plan, grid, frames[size_t(views[k].frame)], views[k].frame, options, corrections[k]));
  return out;
}

/// A camera the solve moved beyond any pose error SLAM leaves (or not finitely: a view seen
/// edge-on) keeps its pose.
void keepBelievable(std::vector<ViewCorrection>& corrections) {
  for (auto& c : corrections)
    if (!c.vector().allFinite() || std::abs(c.along) > kCoarseSearch || std::abs(c.normal) > kCoarseSearch ||
        std::abs(c.yaw) > kMaxYaw)
      c = ViewCorrection{};
}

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

  // Each corner line (used when there are at least two) says where its view's content must go
  // along the wall: the line found at u belongs on the plan's end. `moved` is where the views
  // already are (their corrections so far), the Jacobians taken there.
  auto anchorMeasurements = [&](const std::vector<FaceView>& moved, const std::vector<ViewCorrection>& so_far) {
    std::vector<CorrectionMeasurement> out_anchors;
    if (anchors.size() < 2) return out_anchors;
    for (const auto& c : anchors)
      for (int k = 0; k < n; ++k) {
        if (views[size_t(k)].frame != c.frame) continue;
        const Eigen::Vector2d q(c.u, face.height - views[size_t(k)].camera.centre.z());
        const Eigen::Vector2d done = contentMotion(views[size_t(k)], face, so_far[size_t(k)], q);
        CorrectionMeasurement m;
        m.b = k;
        m.Jb = contentMotionJacobian(moved[size_t(k)], face, q + done);
        m.value = Eigen::Vector2d((c.end == 0 ? 0.0 : face.length) - c.u - done.x(), 0.0);
        m.sigma = kAnchorSigma;
        m.along_only = true;
        out_anchors.push_back(m);
      }
    return out_anchors;
  };
  // Solves for increments on top of `so_far`; the prior holds the total near zero.
  auto solve = [&](std::vector<CorrectionMeasurement> measured, const std::vector<FaceView>& moved,
                   const std::vector<ViewCorrection>& so_far, double reject) {
    const auto anchored = anchorMeasurements(moved, so_far);
    measured.insert(measured.end(), anchored.begin(), anchored.end());
    std::vector<Eigen::Vector3d> prior;
    for (const auto& c : so_far) prior.push_back(-c.vector());
    const auto increments = solveCorrections(n, measured, prior, kPriorSigma, reject);
    std::vector<ViewCorrection> total;
    for (int k = 0; k < n; ++k) total.push_back(ViewCorrection::of(so_far[size_t(k)].vector() + increments[size_t(k)]));
    return std::pair{total, measured};
  };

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
      const int nx = std::max(1, t.width / tile), ny = std::max(1, t.height / tile);
      for (int ty = 0; ty < ny; ++ty)
        for (int tx = 0; tx < nx; ++tx) {
          const int x0 = t.x + tx * t.width / nx, x1 = t.x + (tx + 1) * t.width / nx;
          const int y0 = t.y + ty * t.height / ny, y1 = t.y + (ty + 1) * t.height / ny;
          const cv::Rect part(x0, y0, x1 - x0, y1 - y0);
          if (auto s = measureShift(*grid[size_t(a)], *grid[size_t(b)], part, {0.0, 0.0}, radius, min_side, separation))
            shifts.push_back(pairMeasurement(moved, face, a, b, centreOf(part, fine, *s), s->cwiseProduct(fine_texel),
                                             kSigmaTexels * fine.su));
        }
    }
  }
  auto [solution, solved] = solve(shifts, moved, coarse_solution, kRejectTexels * fine.su);
  keepBelievable(solution);
  out.corrections = solution;
  std::vector<bool> touched(size_t(n), false);
  std::vector<std::pair<int, int>> measured_pairs;
  for (const auto& m : solved) {
    if (!m.inlier) continue;
    if (m.a < 0) {
      ++out.anchors;
    } else {
      measured_pairs.emplace_back(m.a, m.b);
      touched[size_t(m.a)] = true;
    }
    touched[size_t(m.b)] = true;
  }
  std::sort(measured_pairs.begin(), measured_pairs.end());
  out.measured_pairs = int(std::unique(measured_pairs.begin(), measured_pairs.end()) - measured_pairs.begin());
  out.rejected_pairs = int(coarse_shifts.size()) - out.measured_pairs;
  out.moved_views = int(std::count(touched.begin(), touched.end(), true));
  for (int k = 0; k < n; ++k) {
    const FaceView& v = views[size_t(k)];
    const Eigen::Vector2d centre(0.5 * (v.j0 + v.j1) * face.su, 0.5 * (v.i0 + v.i1) * face.sv);
    out.offsets[size_t(k)] = contentMotion(v, face, out.corrections[size_t(k)], centre);
  }
  return out;
}

}  // namespace cicerone::texturing
