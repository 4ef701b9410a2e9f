#pragma once

#include <cstddef>

#include "core/modeling/extraction_options.h"
#include "core/modeling/point_store.h"
#include "core/slam/probability_grid.h"

namespace cicerone::modeling {

/// Clears `keep` for returns that the occupancy grid does not confirm as occupied (moving
/// people, see DynamicFilterOptions). Returns how many it rejected.
std::size_t rejectUnconfirmedReturns(PointStore& store, const slam::ProbabilityGrid& grid,
                                     const DynamicFilterOptions& options);

/// Statistical outlier removal over the kept points (see OutlierOptions). Returns how many it
/// rejected.
std::size_t rejectStatisticalOutliers(PointStore& store, const OutlierOptions& options);

}  // namespace cicerone::modeling
