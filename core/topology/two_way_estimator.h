#pragma once

#include <cstdint>

#include "core/topology/likelihood_field.h"
#include "core/topology/particle_filter.h"
#include "core/topology/pose_with_covariance.h"
#include "core/topology/revision_data.h"

namespace cicerone::topology {

struct PoseEstimationOptions {
  ParticleFilterOptions filter;
  LikelihoodFieldOptions field;
};

/// Algorithm 2 of the HAM-with-stereo paper (§V): a particle filter starts at the dump
/// `from_step` (a node) and runs step by step to `to_step` (forwards or backwards along the
/// path), moved by the odometry between dumps and weighted by each dump's scan against `map`,
/// the local map of the start node. Returns the pose of `to_step` in the start node's frame.
PoseWithCovariance estimateAlongPath(const RevisionData& data, int from_step, int to_step,
                                     const LikelihoodField& map,
                                     const PoseEstimationOptions& options, std::uint64_t seed);

/// The relative pose of two dumps from odometry alone (the map the guided session leaves).
geometry::Pose2 odometryBetween(const RevisionData& data, int from_step, int to_step);

/// Algorithm 3, two-way pose estimation: forwards from node i to the middle dump k with i's
/// map, backwards from node j to k with j's map, and ⁱTⱼ = ⁱTₖ · (ʲTₖ)⁻¹.
PoseWithCovariance estimateTwoWay(const RevisionData& data, int node_i, int node_j,
                                  const LikelihoodField& map_i, const LikelihoodField& map_j,
                                  const PoseEstimationOptions& options, std::uint64_t seed);

/// Algorithm 2 alone, forwards from node i all the way to node j with i's map: the baseline the
/// paper improves on.
PoseWithCovariance estimateForwardOnly(const RevisionData& data, int node_i, int node_j,
                                       const LikelihoodField& map_i,
                                       const PoseEstimationOptions& options, std::uint64_t seed);

/// The middle dump between two dumps (k = ⌊(i + j) / 2⌋, as the paper picks it).
inline int middleStep(int step_i, int step_j) { return (step_i + step_j) / 2; }

}  // namespace cicerone::topology
