#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/modeling/extraction_options.h"
#include "core/modeling/line_fit.h"
#include "core/modeling/point_store.h"

namespace cicerone::modeling {

/// A straight piece of one scan.
struct ScanSegment {
  LineFit fit;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< first return projected on the line
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< last return projected on the line
  std::int32_t scan = 0;
  std::vector<std::uint32_t> points;  ///< indices into the PointStore

  double length() const { return (b - a).norm(); }
};

/// Split-and-merge on each scan's kept returns in beam order: break into runs at range jumps,
/// split each run recursively at the return farthest from its chord, merge neighbouring pieces
/// that still fit one line, and keep the pieces that are straight, long and dense enough.
std::vector<ScanSegment> segmentScans(const PointStore& store, const ScanSegmentOptions& options);

}  // namespace cicerone::modeling
