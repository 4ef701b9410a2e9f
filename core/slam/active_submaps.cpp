#include "core/slam/active_submaps.h"

namespace cicerone::slam {

ActiveSubmaps::ActiveSubmaps(const SubmapOptions& options, const GridOptions& grid_options)
    : options_(options), grid_options_(grid_options), inserter_(grid_options) {}

std::vector<std::shared_ptr<Submap>> ActiveSubmaps::insert(const RangeData& data,
                                                           const geometry::Pose2& pose,
                                                           std::shared_ptr<Submap>* finished) {
  if (finished) finished->reset();
  if (submaps_.empty() || submaps_.back()->numRangeData() == options_.num_range_data) {
    submaps_.push_back(std::make_shared<Submap>(pose, grid_options_.resolution));
  }
  for (auto& submap : submaps_) {
    inserter_.insert(data, submap->mutableGrid());
    submap->countRangeData();
  }
  std::vector<std::shared_ptr<Submap>> inserted = submaps_;
  if (submaps_.front()->numRangeData() == 2 * options_.num_range_data) {
    submaps_.front()->finish();
    if (finished) *finished = submaps_.front();
    submaps_.erase(submaps_.begin());
  }
  return inserted;
}

}  // namespace cicerone::slam
