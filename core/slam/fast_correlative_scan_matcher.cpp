#include "core/slam/fast_correlative_scan_matcher.h"

#include <algorithm>
#include <cmath>

namespace cicerone::slam {
namespace {

bool higherScore(const auto& a, const auto& b) {
  // Ties are broken by position so that the search order never depends on the sort algorithm.
  if (a.score != b.score) return a.score > b.score;
  if (a.angle != b.angle) return a.angle < b.angle;
  if (a.x != b.x) return a.x < b.x;
  return a.y < b.y;
}

}  // namespace

FastCorrelativeScanMatcher::FastCorrelativeScanMatcher(const ProbabilityGrid& grid,
                                                       const LoopClosureOptions& options)
    : grid_(grid), options_(options) {
  levels_.reserve(size_t(options.branch_and_bound_depth));
  for (int h = 0; h < options.branch_and_bound_depth; ++h) levels_.emplace_back(grid, 1 << h);
}

float FastCorrelativeScanMatcher::score(const std::vector<Eigen::Array2i>& scan, int level, int x,
                                        int y) const {
  const PrecomputationGrid& g = levels_[size_t(level)];
  int sum = 0;
  for (const auto& c : scan) sum += g.value(c.x() + x, c.y() + y);
  return PrecomputationGrid::toProbability(0) +
         (PrecomputationGrid::toProbability(255) - PrecomputationGrid::toProbability(0)) *
             float(sum) / (255.0f * float(scan.size()));
}

bool FastCorrelativeScanMatcher::match(const geometry::Pose2& initial,
                                       const std::vector<Eigen::Vector2f>& points,
                                       double min_score, double linear_window,
                                       double angular_window, ScanMatch* result) const {
  if (points.empty() || levels_.empty()) return false;
  const double res = grid_.resolution();
  const double step = angularSearchStep(res, points);
  const int n_angles = int(std::ceil(angular_window / step));
  const int linear_cells = int(std::ceil(linear_window / res));
  // The scan rotated by each search angle and placed at the initial translation, in cells.
  std::vector<std::vector<Eigen::Array2i>> scans;
  scans.reserve(size_t(2 * n_angles + 1));
  for (int k = -n_angles; k <= n_angles; ++k) {
    const geometry::Pose2 pose(initial.x(), initial.y(), initial.theta() + k * step);
    std::vector<Eigen::Array2i> cells;
    cells.reserve(points.size());
    for (const auto& p : points) cells.push_back(grid_.cellIndex(pose * p.cast<double>()));
    scans.push_back(std::move(cells));
  }
  const int top = int(levels_.size()) - 1;
  const int block = 1 << top;
  std::vector<Candidate> candidates;
  for (int a = 0; a < int(scans.size()); ++a) {
    for (int x = -linear_cells; x <= linear_cells; x += block) {
      for (int y = -linear_cells; y <= linear_cells; y += block) {
        candidates.push_back({a, x, y, score(scans[size_t(a)], top, x, y)});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), higherScore<Candidate, Candidate>);
  const Candidate best = branchAndBound(scans, candidates, top, float(min_score), linear_cells);
  if (best.score <= float(min_score)) return false;
  result->score = best.score;
  result->pose = geometry::Pose2(initial.x() + best.x * res, initial.y() + best.y * res,
                                 initial.theta() + (best.angle - n_angles) * step);
  return true;
}

FastCorrelativeScanMatcher::Candidate FastCorrelativeScanMatcher::branchAndBound(
    const std::vector<std::vector<Eigen::Array2i>>& scans, std::vector<Candidate>& candidates,
    int level, float min_score, int linear_cells) const {
  if (level == 0) return candidates.empty() ? Candidate{0, 0, 0, min_score} : candidates.front();
  Candidate best{0, 0, 0, min_score};
  const int half = 1 << (level - 1);
  for (const Candidate& c : candidates) {
    if (c.score <= best.score) break;  // sorted: nothing later can beat the best
    std::vector<Candidate> children;
    children.reserve(4);
    for (int dx : {0, half}) {
      for (int dy : {0, half}) {
        const int x = c.x + dx, y = c.y + dy;
        if (x > linear_cells || y > linear_cells) continue;
        children.push_back({c.angle, x, y, score(scans[size_t(c.angle)], level - 1, x, y)});
      }
    }
    std::sort(children.begin(), children.end(), higherScore<Candidate, Candidate>);
    const Candidate found = branchAndBound(scans, children, level - 1, best.score, linear_cells);
    if (found.score > best.score) best = found;
  }
  return best;
}

}  // namespace cicerone::slam
