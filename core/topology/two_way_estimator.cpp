#include "core/topology/two_way_estimator.h"

namespace cicerone::topology {

PoseWithCovariance estimateAlongPath(const RevisionData& data, int from_step, int to_step,
                                     const LikelihoodField& map,
                                     const PoseEstimationOptions& options, std::uint64_t seed) {
  ParticleFilter filter(options.filter, seed);
  const int direction = to_step >= from_step ? 1 : -1;
  for (int t = from_step + direction; t != to_step + direction; t += direction) {
    const RevisionStep& previous = data.steps[size_t(t - direction)];
    const RevisionStep& current = data.steps[size_t(t)];
    // The wheels' motion between the two dumps is recorded on the later one.
    const RevisionStep& motion = direction > 0 ? current : previous;
    filter.predict(previous.odometry_pose.between(current.odometry_pose), motion.distance_travelled,
                   motion.rotation_travelled);
    filter.update(map, current.scan);
  }
  return filter.estimate();
}

geometry::Pose2 odometryBetween(const RevisionData& data, int from_step, int to_step) {
  return data.steps[size_t(from_step)].odometry_pose.between(
      data.steps[size_t(to_step)].odometry_pose);
}

PoseWithCovariance estimateTwoWay(const RevisionData& data, int node_i, int node_j,
                                  const LikelihoodField& map_i, const LikelihoodField& map_j,
                                  const PoseEstimationOptions& options, std::uint64_t seed) {
  const int step_i = data.nodes[size_t(node_i)].step;
  const int step_j = data.nodes[size_t(node_j)].step;
  const int k = middleStep(step_i, step_j);
  const PoseWithCovariance i_T_k = estimateAlongPath(data, step_i, k, map_i, options, seed);
  const PoseWithCovariance j_T_k =
      estimateAlongPath(data, step_j, k, map_j, options, seed ^ 0x9e3779b97f4a7c15ull);
  return compose(i_T_k, inverse(j_T_k));
}

PoseWithCovariance estimateForwardOnly(const RevisionData& data, int node_i, int node_j,
                                       const LikelihoodField& map_i,
                                       const PoseEstimationOptions& options, std::uint64_t seed) {
  return estimateAlongPath(data, data.nodes[size_t(node_i)].step, data.nodes[size_t(node_j)].step,
                           map_i, options, seed);
}

}  // namespace cicerone::topology
