#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>

#include "core/geometry/pose2.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct PersistentReturnsOptions {
  double cell = 0.15;  ///< m, grid cell (odom frame)
  /// s without a return that still continues a cell's streak: as long as a look-around turn
  /// keeps a place out of view. (Beams passing through a cell do not end its streak: tracing
  /// every beam would cost more than the whole tracker.)
  double max_gap = 14.0;
  /// s without a return that still continues a cell's *steady* streak (legs flicker, someone
  /// may pass in front for a moment).
  double steady_gap = 1.0;
  double depth = 0.05;   ///< m a return is pushed along its beam: about a leg's radius, so the
                         ///< cell is that of the object's centre, where the leg detector puts it
  double memory = 20.0;  ///< s a cell is remembered after its last return
};

/// Since when each place (odom frame) has returned the laser without a long break: every beam,
/// not only leg-shaped ones. A lost person cannot be something that was already there while she
/// was seen elsewhere: the corner of a pedestal she walked past looks like a leg once the robot
/// stands next to it, but its returns began long before she was lost.
class PersistentReturns {
 public:
  explicit PersistentReturns(PersistentReturnsOptions options = {}) : options_(options) {}

  void observe(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser);
  /// Start of the current streak of returns at p (its cell), or +infinity when p returned nothing
  /// in the last max_gap seconds before t.
  double heldSince(const Eigen::Vector2d& p, double t) const;
  /// The newest steady-streak start among beams [first, last] of `scan` (taken at
  /// T_odom_laser): since when every part of that leg-shaped interval has been returning.
  double intervalHeldSince(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser,
                           int first, int last) const;
  void expire(double t);
  void clear() { cells_.clear(); }

 private:
  struct Cell {
    double first = 0.0;
    double first_steady = 0.0;
    double last = 0.0;
  };
  std::int64_t keyOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d placeOf(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser,
                          size_t beam) const;
  PersistentReturnsOptions options_;
  std::unordered_map<std::int64_t, Cell> cells_;
};

}  // namespace cicerone::people
