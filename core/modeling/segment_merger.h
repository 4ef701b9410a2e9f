#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/modeling/extraction_options.h"
#include "core/modeling/line_fit.h"
#include "core/modeling/scan_segmenter.h"

namespace cicerone::modeling {

/// Scan pieces that lie on one line: one wall candidate (perhaps with gaps along it).
struct LineCluster {
  LineFit fit;                                  ///< over all points of all its pieces
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< extent of the pieces along the line
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  std::vector<std::uint32_t> segments;  ///< indices of its ScanSegments
};

/// Merges scan pieces across scans: longest first, each piece joins the line it is nearly
/// parallel to, near (max_offset) and overlapping or close along (max_gap); the line is refitted
/// over all points each time (total least squares, from merged statistics). Then lines that
/// satisfy the same test, with gaps up to `line_gap` along them, are merged with each other
/// until none are left: one wall interrupted by occlusions or doors becomes one line.
std::vector<LineCluster> mergeSegments(const std::vector<ScanSegment>& segments,
                                       const MergeOptions& options, double line_gap);

}  // namespace cicerone::modeling
