#include "core/modeling/segment_merger.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace cicerone::modeling {
namespace {

constexpr double kIndexCell = 1.0;  ///< m, cells of the spatial index of lines

std::int64_t cellKey(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }

/// Whether the piece a..b (with its direction) belongs to the line of `fit` whose extent is
/// ea..eb; returns the mean offset if it does, a negative number if not.
double fitsLine(const LineFit& fit, const Eigen::Vector2d& ea, const Eigen::Vector2d& eb,
                const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& direction, double max_angle, double max_offset,
                double max_gap) {
  if (std::abs(fit.direction().dot(direction)) < std::cos(max_angle)) return -1.0;
  const double oa = std::abs(fit.distance(a)), ob = std::abs(fit.distance(b));
  if (oa > max_offset || ob > max_offset) return -1.0;
  const double c0 = fit.along(ea), c1 = fit.along(eb);
  const double s0 = fit.along(a), s1 = fit.along(b);
  const double gap =
      std::max({std::min(s0, s1) - std::max(c0, c1), std::min(c0, c1) - std::max(s0, s1), 0.0});
  return gap <= max_gap ? 0.5 * (oa + ob) : -1.0;
}

/// The extent of the union of two extents, on the line of `fit`.
void extend(const LineFit& fit, const Eigen::Vector2d ends[4], Eigen::Vector2d& a,
            Eigen::Vector2d& b) {
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 4; ++k) {
    const double s = fit.along(ends[k]);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  a = fit.pointAt(lo);
  b = fit.pointAt(hi);
}

Eigen::Vector2d directionOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return d.norm() > 1e-12 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

/// Cells of the line index that a segment passes through (sampled every half cell).
template <typename F>
void forCells(const Eigen::Vector2d& a, const Eigen::Vector2d& b, F&& f) {
  const int steps = std::max(1, int(std::ceil((b - a).norm() / (0.5 * kIndexCell))));
  std::int64_t last_x = INT64_MIN, last_y = INT64_MIN;
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (double(k) / steps);
    const auto x = std::int64_t(std::floor(p.x() / kIndexCell));
    const auto y = std::int64_t(std::floor(p.y() / kIndexCell));
    if (x != last_x || y != last_y) f(x, y);
    last_x = x;
    last_y = y;
  }
}

}  // namespace

std::vector<LineCluster> mergeSegments(const std::vector<ScanSegment>& segments,
                                       const MergeOptions& options, double line_gap) {
  std::vector<std::uint32_t> order(segments.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return segments[x].length() > segments[y].length();
  });

  // Pass 1: pieces into lines, looked up through a coarse grid of the lines' cells.
  std::vector<LineCluster> lines;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> index;
  std::vector<std::uint32_t> stamp;  // per line: the last piece it was a candidate for
  auto enroll = [&](std::uint32_t line, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    forCells(a, b, [&](std::int64_t x, std::int64_t y) {
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          auto& cell = index[cellKey(x + dx, y + dy)];
          if (cell.empty() || cell.back() != line) cell.push_back(line);
        }
    });
  };
  for (std::uint32_t k : order) {
    const ScanSegment& s = segments[k];
    const Eigen::Vector2d direction = directionOf(s.a, s.b);
    double best = 1e300;
    std::int64_t best_line = -1;
    forCells(s.a, s.b, [&](std::int64_t x, std::int64_t y) {
      const auto it = index.find(cellKey(x, y));
      if (it == index.end()) return;
      for (std::uint32_t l : it->second) {
        if (stamp[l] == k + 1) continue;
        stamp[l] = k + 1;
        const LineCluster& line = lines[l];
        const double offset = fitsLine(line.fit, line.a, line.b, s.a, s.b, direction,
                                       options.max_angle, options.max_offset, options.max_gap);
        if (offset >= 0 && offset < best) {
          best = offset;
          best_line = l;
        }
      }
    });
    if (best_line < 0) {
      LineCluster line{s.fit, s.a, s.b, {k}};
      lines.push_back(std::move(line));
      stamp.push_back(0);
      enroll(std::uint32_t(lines.size() - 1), s.a, s.b);
      continue;
    }
    LineCluster& line = lines[std::size_t(best_line)];
    line.fit.merge(s.fit);
    const Eigen::Vector2d ends[4] = {line.a, line.b, s.a, s.b};
    extend(line.fit, ends, line.a, line.b);
    line.segments.push_back(k);
    enroll(std::uint32_t(best_line), s.a, s.b);  // the rest of the line is enrolled already
  }

  // Pass 2: lines into lines, across larger gaps, until nothing merges.
  std::vector<bool> alive(lines.size(), true);
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!alive[i]) continue;
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        if (!alive[j]) continue;
        LineCluster& li = lines[i];
        LineCluster& lj = lines[j];
        // Test against the line with more points: its fit is the better reference.
        const bool i_ref = li.fit.count() >= lj.fit.count();
        const LineCluster& ref = i_ref ? li : lj;
        const LineCluster& other = i_ref ? lj : li;
        if (fitsLine(ref.fit, ref.a, ref.b, other.a, other.b, directionOf(other.a, other.b),
                     options.max_angle, options.max_offset, line_gap) < 0)
          continue;
        li.fit.merge(lj.fit);
        const Eigen::Vector2d ends[4] = {li.a, li.b, lj.a, lj.b};
        extend(li.fit, ends, li.a, li.b);
        li.segments.insert(li.segments.end(), lj.segments.begin(), lj.segments.end());
        alive[j] = false;
        merged = true;
      }
    }
  }
  std::vector<LineCluster> out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (alive[i]) out.push_back(std::move(lines[i]));
  return out;
}

}  // namespace cicerone::modeling
