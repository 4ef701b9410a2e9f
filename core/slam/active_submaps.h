#pragma once

#include <memory>
#include <vector>

#include "core/slam/range_data_inserter.h"
#include "core/slam/submap.h"

namespace cicerone::slam {

/// The (at most) two submaps that scans are inserted into. A new submap starts every
/// num_range_data scans, so they overlap by half: the older one, which is more complete, is
/// the one to match against. A submap is finished after 2 * num_range_data scans.
class ActiveSubmaps {
 public:
  ActiveSubmaps(const SubmapOptions& options, const GridOptions& grid_options);

  /// Inserts `data` (in the local frame, taken at `pose`) into the active submaps. Returns the
  /// submaps it went into; `finished` receives the one that was finished by it, if any.
  std::vector<std::shared_ptr<Submap>> insert(const RangeData& data, const geometry::Pose2& pose,
                                              std::shared_ptr<Submap>* finished);

  /// The submap to match against (empty before the first insertion).
  std::shared_ptr<const Submap> matchingSubmap() const {
    return submaps_.empty() ? nullptr : submaps_.front();
  }
  const std::vector<std::shared_ptr<Submap>>& submaps() const { return submaps_; }

 private:
  SubmapOptions options_;
  GridOptions grid_options_;
  RangeDataInserter inserter_;
  std::vector<std::shared_ptr<Submap>> submaps_;
};

}  // namespace cicerone::slam
