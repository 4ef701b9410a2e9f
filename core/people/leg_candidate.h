#pragma once

#include <Eigen/Core>

namespace cicerone::people {

/// One leg-shaped scan interval (Milella et al. §3.1): a run of continuous beams whose two edges
/// jump away in depth, with a width that fits a human leg.
struct LegCandidate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< estimated leg centre, laser frame
  double width = 0.0;  ///< end-point distance plus one beam spacing (m)
  int first_beam = 0;  ///< index j of the interval's first beam
  int last_beam = 0;   ///< index m of its last beam
  /// Wider than one leg but narrow enough for two legs seen as one blob (legs together).
  bool both_legs = false;
  // The tracker's verdicts on it (PeopleTracker::update), for FOLLOW's safety rules:
  bool person = false;   ///< taken by a confirmed person
  bool clutter = false;  ///< on the clutter map: a chair or table leg, an easel, a jamb
};

}  // namespace cicerone::people
