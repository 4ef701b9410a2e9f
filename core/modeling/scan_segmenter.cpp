#include "core/modeling/scan_segmenter.h"

#include <cmath>

namespace cicerone::modeling {
namespace {

using Indices = std::vector<std::uint32_t>;

double distanceToChord(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double n = d.norm();
  if (n < 1e-9) return (p - a).norm();
  return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / n;
}

/// Splits run[first..last] at the point farthest from the chord while it is too far; appends
/// the [first, last] bounds of the pieces to `pieces`, in order.
void split(const PointStore& store, const Indices& run, std::size_t first, std::size_t last,
           double threshold, std::vector<std::pair<std::size_t, std::size_t>>& pieces) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  std::vector<std::pair<std::size_t, std::size_t>> done;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    double worst = 0.0;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d =
          distanceToChord(store.points[run[k]], store.points[run[i]], store.points[run[j]]);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (worst > threshold && at > i && at < j) {
      // Right half pushed first, so the left half is finished first: pieces come out in order.
      stack.push_back({at, j});
      stack.push_back({i, at});
    } else {
      done.push_back({i, j});
    }
  }
  pieces.insert(pieces.end(), done.begin(), done.end());
}

LineFit fitOf(const PointStore& store, const Indices& run, std::size_t i, std::size_t j) {
  LineFit fit;
  for (std::size_t k = i; k <= j; ++k) fit.add(store.points[run[k]]);
  return fit;
}

double maxResidual(const PointStore& store, const Indices& run, std::size_t i, std::size_t j,
                   const LineFit& fit) {
  double worst = 0.0;
  for (std::size_t k = i; k <= j; ++k)
    worst = std::max(worst, std::abs(fit.distance(store.points[run[k]])));
  return worst;
}

void segmentRun(const PointStore& store, const Indices& run, std::int32_t scan,
                const ScanSegmentOptions& options, std::vector<ScanSegment>& out) {
  if (run.size() < std::size_t(options.min_points)) return;
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  split(store, run, 0, run.size() - 1, options.split_distance, pieces);
  // Merge: neighbouring pieces whose union still fits one line within the split distance
  // (splitting at a single point can cut a straight wall in two).
  std::vector<std::pair<std::size_t, std::size_t>> merged;
  for (const auto& piece : pieces) {
    if (!merged.empty()) {
      auto& last = merged.back();
      const LineFit fit = fitOf(store, run, last.first, piece.second);
      if (maxResidual(store, run, last.first, piece.second, fit) <= options.split_distance) {
        last.second = piece.second;
        continue;
      }
    }
    merged.push_back(piece);
  }
  for (const auto& [i, j] : merged) {
    if (j - i + 1 < std::size_t(options.min_points)) continue;
    ScanSegment s;
    s.fit = fitOf(store, run, i, j);
    if (s.fit.rms() > options.max_rms) continue;
    s.a = s.fit.pointAt(s.fit.along(store.points[run[i]]));
    s.b = s.fit.pointAt(s.fit.along(store.points[run[j]]));
    if (s.length() < options.min_length) continue;
    s.scan = scan;
    s.points.assign(run.begin() + std::ptrdiff_t(i), run.begin() + std::ptrdiff_t(j) + 1);
    out.push_back(std::move(s));
  }
}

}  // namespace

std::vector<ScanSegment> segmentScans(const PointStore& store, const ScanSegmentOptions& options) {
  std::vector<ScanSegment> out;
  Indices run;
  for (std::size_t s = 0; s < store.numScans(); ++s) {
    // Breakpoint threshold (Borges and Aldon 2004): neighbouring returns on one surface seen at
    // break_angle to the beam are r * sin(dphi) / sin(break_angle - dphi) apart.
    const double dphi = store.angle_increment[s];
    const double factor = std::sin(dphi) / std::sin(std::max(1e-3, options.break_angle - dphi));
    run.clear();
    Eigen::Vector2d previous = Eigen::Vector2d::Zero();
    for (std::size_t i = store.scan_begin[s]; i < store.scan_begin[s + 1]; ++i) {
      if (!store.keep[i]) continue;
      const Eigen::Vector2d& p = store.points[i];
      if (!run.empty()) {
        const double r = (previous - store.origin[s]).norm();
        if ((p - previous).norm() > r * factor + options.break_noise) {
          segmentRun(store, run, std::int32_t(s), options, out);
          run.clear();
        }
      }
      run.push_back(std::uint32_t(i));
      previous = p;
    }
    segmentRun(store, run, std::int32_t(s), options, out);
  }
  return out;
}

}  // namespace cicerone::modeling
