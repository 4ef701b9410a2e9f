#include "core/imaging/vertical_lines.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/imaging/cv_image_view.h"

namespace cicerone::imaging {
namespace {

struct Segment {
  double x0, y0, x1, y1;
  double length() const { return std::hypot(x1 - x0, y1 - y0); }
  double midX() const { return 0.5 * (x0 + x1); }
};

// Offset of a peak from three samples of a parabola through them (in [-0.5, 0.5]).
double parabolaPeak(float left, float centre, float right) {
  const double denominator = double(left) - 2.0 * centre + right;
  if (std::abs(denominator) < 1e-9) return 0.0;
  return std::clamp(0.5 * (double(left) - right) / denominator, -0.5, 0.5);
}

// The line's column refined row by row: the |d/dx| peak within ±2 px of the Hough column,
// a parabola through it; the median over the rows (robust to rows where the edge is weak).
bool refine(const cv::Mat& absGx, VerticalLine& line, double minGradient) {
  std::vector<double> xs;
  double contrast = 0.0;
  const int x0 = int(std::lround(line.x));
  for (int y = std::max(0, int(line.yTop)); y <= std::min(absGx.rows - 1, int(line.yBottom)); ++y) {
    const float* row = absGx.ptr<float>(y);
    int best = -1;
    for (int x = std::max(1, x0 - 2); x <= std::min(absGx.cols - 2, x0 + 2); ++x)
      if (best < 0 || row[x] > row[best]) best = x;
    if (best < 0 || row[best] < minGradient) continue;
    xs.push_back(best + parabolaPeak(row[best - 1], row[best], row[best + 1]));
    contrast += row[best];
  }
  if (xs.empty()) return false;
  const auto mid = xs.begin() + std::ptrdiff_t(xs.size() / 2);
  std::nth_element(xs.begin(), mid, xs.end());
  line.x = *mid;
  line.contrast = contrast / double(xs.size());
  return true;
}

}  // namespace

std::vector<VerticalLine> findVerticalLines(const GrayImage& image, const VerticalLineOptions& o) {
  std::vector<VerticalLine> lines;
  if (image.empty() || image.width < 8 || image.height < 8) return lines;
  const cv::Mat gray = cvView(image);
  cv::Mat gx, gy;
  // Sobel's 3x3 kernel weighs a grey step by 4 (x: 1-2-1 rows, 2 px apart): /4 gives levels
  // per step, 8 per px; we keep the per-step scale, which is the edge's contrast.
  cv::Sobel(gray, gx, CV_32F, 1, 0, 3, 0.25);
  cv::Sobel(gray, gy, CV_32F, 0, 1, 3, 0.25);
  const cv::Mat absGx = cv::abs(gx), absGy = cv::abs(gy);
  // Edge pixels of vertical edges: a strong horizontal gradient, the vertical one much weaker.
  cv::Mat edges = (absGx >= o.minGradient) & (absGx > 3.0 * absGy);
  const double tilt = o.maxTiltDegrees * std::numbers::pi / 180.0;
  const double minLength = o.minLengthShare * image.height;
  std::vector<cv::Vec4i> found;
  cv::HoughLinesP(edges, found, 1.0, std::numbers::pi / 360.0, int(minLength / 2), minLength,
                  o.maxGap);
  std::vector<Segment> segments;
  for (const auto& l : found) {
    Segment s{double(l[0]), double(l[1]), double(l[2]), double(l[3])};
    if (s.y0 > s.y1) std::swap(s.x0, s.x1), std::swap(s.y0, s.y1);
    if (std::atan2(std::abs(s.x1 - s.x0), s.y1 - s.y0) <= tilt) segments.push_back(s);
  }
  // Merge segments of one edge (Hough gives several, a pixel apart or one above the other).
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.midX() < b.midX(); });
  for (const Segment& s : segments) {
    if (!lines.empty() && s.midX() - lines.back().x <= o.mergeDistance) {
      VerticalLine& l = lines.back();
      const double w = l.length + s.length();
      l.x = (l.x * l.length + s.midX() * s.length()) / w;
      l.yTop = std::min(l.yTop, s.y0);
      l.yBottom = std::max(l.yBottom, s.y1);
      l.length = w;
      continue;
    }
    lines.push_back({s.midX(), s.y0, s.y1, s.length(), 0.0});
  }
  std::vector<VerticalLine> refined;
  for (VerticalLine& l : lines)
    if (refine(absGx, l, o.minGradient)) refined.push_back(l);
  std::sort(refined.begin(), refined.end(),
            [](const VerticalLine& a, const VerticalLine& b) { return a.length > b.length; });
  return refined;
}

}  // namespace cicerone::imaging
