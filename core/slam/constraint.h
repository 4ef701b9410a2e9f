#pragma once

#include "core/geometry/pose2.h"

namespace cicerone::slam {

/// A measured pose of a node (scan) in a submap's frame: T_submap_node.
struct Constraint {
  enum class Kind { kIntraSubmap, kLoopClosure };
  int submap = 0;
  int node = 0;
  geometry::Pose2 relative;
  double translation_sigma = 0.02;  ///< m
  double rotation_sigma = 0.01;     ///< rad
  Kind kind = Kind::kIntraSubmap;
  double score = 0.0;  ///< loop closures: match score
  bool active = true;  ///< false once the optimiser has rejected it as an outlier
};

}  // namespace cicerone::slam
