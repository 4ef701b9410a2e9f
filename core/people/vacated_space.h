#pragma once

#include <Eigen/Core>
#include <span>

#include "core/sensors/laser_scan.h"

namespace cicerone::people {

/// What the current scan says about a place where a leg stood a moment ago.
enum class PlaceEvidence {
  Vacated,   ///< the beams over it reach beyond it (or end in front of it on her own legs now)
  Occupied,  ///< something still returns there, or in front of it
  Unknown,   ///< outside the view, or too close to the scan's borders
};

struct VacatedSpaceOptions {
  /// m either side of the place's centre line whose beams are checked (at least the nearest
  /// one): narrower than the thinnest clutter leg (3 cm), so a beam past a static leg's edge,
  /// or past a door jamb beside a person's old place, does not count for or against.
  double half_width = 0.06;
  /// m beyond the place's centre a beam must reach to have passed through it: a leg still
  /// standing there returns ≈ its radius in front of its centre, plus the laser noise.
  double beyond = 0.08;
  double own_leg_radius = 0.12;  ///< m, a beam ending this near a current leg ends on her
};

/// The motion test that ego-motion artefacts cannot pass: a person who moved has left her old
/// place empty, while a chair or table leg whose candidate seemed to move (legs coming into view
/// one after the other, the association hopping between neighbouring legs, an odometry error) is
/// still there. `place` and `own_legs` are in the scan's laser frame.
PlaceEvidence placeEvidence(const sensors::LaserScan& scan, const Eigen::Vector2d& place,
                            std::span<const Eigen::Vector2d> own_legs,
                            const VacatedSpaceOptions& options = {});

}  // namespace cicerone::people
