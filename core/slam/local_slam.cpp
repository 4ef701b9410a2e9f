#include "core/slam/local_slam.h"

#include <cmath>

#include "core/slam/scan_match.h"

namespace cicerone::slam {

LocalSlam::LocalSlam(const SlamOptions& options)
    : options_(options),
      submaps_(options.submaps, options.grid),
      correlative_(options.correlative),
      ceres_(options.ceres) {}

geometry::Pose2 LocalSlam::predict(const sensors::LaserScan& scan, bool& suspect) {
  suspect = false;
  geometry::Pose2 delta;
  if (scan.has_odometry_pose) {
    const geometry::Pose2& o = scan.odometry_pose;
    const bool finite = std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.theta());
    if (!finite) {
      suspect = true;
    } else {
      if (last_odometry_) {
        delta = last_odometry_->between(o);
        const double dt = last_time_ ? std::abs(scan.timestamp - *last_time_) : 0.0;
        const double max_step =
            std::max(options_.odometry.min_jump_distance, options_.odometry.max_linear_speed * dt);
        const double max_turn =
            std::max(options_.odometry.min_jump_angle, options_.odometry.max_angular_speed * dt);
        suspect = std::hypot(delta.x(), delta.y()) > max_step || std::abs(delta.theta()) > max_turn;
      }
      last_odometry_ = o;
    }
  }
  return last_pose_ * delta;
}

bool LocalSlam::motionFilterAccepts(sensors::Timestamp time, const geometry::Pose2& pose) const {
  if (!last_insert_time_) return true;
  const auto& o = options_.motion_filter;
  return time - *last_insert_time_ > o.max_time || pose.distanceTo(last_insert_pose_) > o.max_distance ||
         std::abs(geometry::angleDiff(pose.theta(), last_insert_pose_.theta())) > o.max_angle;
}

void LocalSlam::ignoreLegs(const sensors::LaserScan& scan, const RangeData& data,
                           const std::vector<int>& return_beams, const ProbabilityGrid& grid,
                           const geometry::Pose2& predicted, std::vector<float>& weights) {
  leg_detector_.detect(scan, legs_);
  if (legs_.empty()) return;
  // Which candidate each beam belongs to; the edge beams of a leg graze it and land anywhere
  // between it and the wall behind, so one beam either side counts too.
  leg_beams_.assign(scan.ranges.size(), -1);
  const int n = int(scan.ranges.size());
  for (size_t k = 0; k < legs_.size(); ++k) {
    const auto& leg = legs_[k];
    for (int b = std::max(0, leg.first_beam - 1); b <= std::min(n - 1, leg.last_beam + 1); ++b) {
      leg_beams_[size_t(b)] = int(k);
    }
  }
  // A leg-shaped object whose returns the submap already holds as occupied stands still (a
  // post, the end of a wall seen end-on): it stays matched. A walking leg rarely hits the same
  // cells twice.
  std::vector<double> sum(legs_.size(), 0.0);
  std::vector<int> count(legs_.size(), 0);
  for (size_t i = 0; i < data.returns.size(); ++i) {
    const int k = leg_beams_[size_t(return_beams[i])];
    if (k < 0) continue;
    const Eigen::Vector2d at = predicted * data.returns[i].cast<double>();
    sum[size_t(k)] += grid.probabilityOr(grid.cellIndex(at), 0.5f);
    ++count[size_t(k)];
  }
  for (size_t i = 0; i < data.returns.size(); ++i) {
    const int k = leg_beams_[size_t(return_beams[i])];
    if (k < 0) continue;
    const bool mapped = count[size_t(k)] > 0 && sum[size_t(k)] / count[size_t(k)] >= 0.6;
    if (!mapped) weights[i] = 0.0f;
  }
}

LocalSlamResult LocalSlam::addScan(const sensors::LaserScan& scan) {
  ++stats_.scans;
  LocalSlamResult result;
  result.time = scan.timestamp;
  const bool backwards = last_time_ && scan.timestamp < *last_time_;
  if (backwards) ++stats_.time_backwards;

  std::vector<int> return_beams;
  RangeData data = filterScan(scan, options_.filter, stats_.input, &return_beams);
  // The weights come from the beam-order spacing of all returns, before any thinning.
  std::vector<float> weights = samplingWeights(data.returns, options_.filter.sampling_spacing);
  {
    const auto kept = voxelFilterIndices(data.returns, options_.filter.voxel_size);
    std::vector<Eigen::Vector2f> points;
    std::vector<float> kept_weights;
    points.reserve(kept.size());
    kept_weights.reserve(kept.size());
    std::vector<int> kept_beams;
    kept_beams.reserve(kept.size());
    for (size_t i : kept) {
      points.push_back(data.returns[i]);
      kept_weights.push_back(weights[i]);
      kept_beams.push_back(return_beams[i]);
    }
    data.returns = std::move(points);
    weights = std::move(kept_weights);
    return_beams = std::move(kept_beams);
  }
  bool suspect = false;
  geometry::Pose2 predicted = predict(scan, suspect);
  if (!backwards) last_time_ = scan.timestamp;

  result.local_pose = predicted;
  auto grid_submap = submaps_.matchingSubmap();
  if (grid_submap && grid_submap->numRangeData() < options_.submaps.min_range_data_for_matching) {
    grid_submap = nullptr;
  }
  // Only a scan that is matched needs its legs found.
  if (grid_submap && options_.filter.ignore_legs_in_matching) {
    ignoreLegs(scan, data, return_beams, grid_submap->grid(), predicted, weights);
  }
  const bool enough_points = int(data.returns.size()) >= options_.filter.min_points;
  if (!enough_points) ++stats_.empty_scans;
  if (grid_submap && enough_points) {
    const ProbabilityGrid& grid = grid_submap->grid();
    geometry::Pose2 initial = predicted;
    if (options_.correlative.enabled) {
      // A coarser point set is plenty for the exhaustive search.
      const auto kept = voxelFilterIndices(data.returns, 4.0f * options_.filter.voxel_size);
      std::vector<Eigen::Vector2f> coarse;
      std::vector<float> coarse_weights;
      coarse.reserve(kept.size());
      coarse_weights.reserve(kept.size());
      for (size_t i : kept) {
        coarse.push_back(data.returns[i]);
        coarse_weights.push_back(weights[i]);
      }
      ScanMatch match = correlative_.match(predicted, coarse, grid, coarse_weights);
      if (suspect) {
        const ScanMatch stay = correlative_.match(last_pose_, coarse, grid, coarse_weights);
        if (stay.score > match.score) {
          ++stats_.odometry_jumps;
          match = stay;
          predicted = last_pose_;
        }
      }
      initial = match.pose;
    }
    // The translation prior is the odometry prediction (it anchors the match along corridors,
    // where the scan alone is degenerate); the rotation prior is the correlative estimate.
    const geometry::Pose2 prior(predicted.x(), predicted.y(), initial.theta());
    result.local_pose = ceres_.match(prior, initial, data.returns, grid, weights);
    result.score = scoreScan(grid, result.local_pose, data.returns);
    result.matched = true;
  }
  last_pose_ = result.local_pose;

  if (enough_points && !backwards && motionFilterAccepts(scan.timestamp, result.local_pose)) {
    std::shared_ptr<Submap> finished;
    const size_t before = submaps_.submaps().size();
    auto inserted =
        submaps_.insert(transformRangeData(result.local_pose, data), result.local_pose, &finished);
    if (submaps_.submaps().size() + (finished ? 1 : 0) > before) ++stats_.submaps;
    result.inserted = true;
    result.range_data = std::move(data);
    result.insertion_submaps.assign(inserted.begin(), inserted.end());
    result.finished_submap = finished;
    last_insert_time_ = scan.timestamp;
    last_insert_pose_ = result.local_pose;
    ++stats_.nodes;
  }
  return result;
}

}  // namespace cicerone::slam
