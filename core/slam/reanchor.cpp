#include "core/slam/reanchor.h"

#include <cmath>

#include "core/slam/ceres_scan_matcher.h"
#include "core/slam/range_data_inserter.h"
#include "core/slam/scan_filter.h"

namespace cicerone::slam {
namespace {

constexpr double kMaxReanchorShift = 0.15;  // m
constexpr double kMaxReanchorTurn = 0.02;   // rad

}  // namespace

ProbabilityGrid renderScans(const std::vector<geometry::Pose2>& poses,
                            const std::vector<std::shared_ptr<const RangeData>>& scans,
                            const GridOptions& options, const geometry::Pose2& T_out_map) {
  ProbabilityGrid grid(options.resolution, Eigen::Vector2d::Zero());
  RangeDataInserter inserter(options);
  for (std::size_t n = 0; n < poses.size() && n < scans.size(); ++n)
    inserter.insert(transformRangeData(T_out_map * poses[n], *scans[n]), grid);
  grid.finishUpdates();
  return grid;
}

std::optional<geometry::Pose2> fitFirstScan(const geometry::Pose2& pose, const RangeData& data,
                                            const ProbabilityGrid& map, const SlamOptions& options) {
  if (int(data.returns.size()) < options.filter.min_points) return std::nullopt;
  const std::vector<float> weights = samplingWeights(data.returns, options.filter.sampling_spacing);
  const geometry::Pose2 fitted = CeresScanMatcher(options.ceres).match(pose, pose, data.returns, map, weights);
  // A correction of a few centimetres and tenths of a degree is what a young submap's bias
  // gives; much more means the first scan does not fit the map.
  const geometry::Pose2 shift = pose.between(fitted);
  if (std::hypot(shift.x(), shift.y()) > kMaxReanchorShift || std::abs(shift.theta()) > kMaxReanchorTurn)
    return std::nullopt;
  return fitted;
}

}  // namespace cicerone::slam
