#include "core/slam/range_data_inserter.h"

#include <cmath>

namespace cicerone::slam {
namespace {

int fixedLogOdds(float p) {
  return int(std::lround(std::log(p / (1.0f - p)) * ProbabilityGrid::kLogOddsScale));
}

}  // namespace

RangeDataInserter::RangeDataInserter(const GridOptions& options)
    : hit_delta_(fixedLogOdds(options.hit_probability)),
      miss_delta_(fixedLogOdds(options.miss_probability)) {}

void RangeDataInserter::insert(const RangeData& data, ProbabilityGrid& grid) const {
  const Eigen::Vector2d origin = data.origin.cast<double>();
  grid.growToInclude(origin);
  for (const auto& p : data.returns) grid.growToInclude(p.cast<double>());
  for (const auto& p : data.misses) grid.growToInclude(p.cast<double>());

  grid.beginUpdate();
  // Hits first: a cell that holds an end point is occupied evidence even if another beam of
  // the same scan grazes it.
  for (const auto& p : data.returns) grid.applyLogOdds(grid.cellIndex(p.cast<double>()), hit_delta_);
  auto miss = [&](const Eigen::Array2i& c) { grid.applyLogOdds(c, miss_delta_); };
  for (const auto& p : data.returns) traceRay(grid, data.origin, p, miss);
  for (const auto& p : data.misses) {
    traceRay(grid, data.origin, p, miss);
    miss(grid.cellIndex(p.cast<double>()));  // the end of a no-return ray is free too
  }
}

}  // namespace cicerone::slam
