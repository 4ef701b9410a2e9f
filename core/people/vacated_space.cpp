#include "core/people/vacated_space.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cicerone::people {

PlaceEvidence placeEvidence(const sensors::LaserScan& scan, const Eigen::Vector2d& place,
                            std::span<const Eigen::Vector2d> own_legs,
                            const VacatedSpaceOptions& options) {
  const double r = place.norm();
  const int n = int(scan.ranges.size());
  if (n < 3 || r <= options.half_width || !(scan.angle_increment != 0.0f))
    return PlaceEvidence::Unknown;
  const double bearing = std::atan2(place.y(), place.x());
  const double half = std::asin(std::min(1.0, options.half_width / r));
  const double step = double(scan.angle_increment);
  double lo = (bearing - half - double(scan.angle_min)) / step;
  double hi = (bearing + half - double(scan.angle_min)) / step;
  if (lo > hi) std::swap(lo, hi);  // a scan sweeping clockwise
  int first = int(std::ceil(lo)), last = int(std::floor(hi));
  // At least the beam nearest the centre, when the footprint falls between two beams.
  if (first > last) first = last = int(std::lround(0.5 * (lo + hi)));
  if (first < 1 || last > n - 2) return PlaceEvidence::Unknown;  // the borders: background unknown
  for (int i = first; i <= last; ++i) {
    if (!scan.isValid(size_t(i))) continue;  // no return: nothing there
    const double range = double(scan.ranges[size_t(i)]);
    if (range >= r + options.beyond) continue;  // passed through
    // Ending at the place itself: something is still there, whoever it is.
    if (range > r - options.own_leg_radius) return PlaceEvidence::Occupied;
    const Eigen::Vector2d end = scan.point(size_t(i)).cast<double>();
    bool on_own_leg = false;
    for (const Eigen::Vector2d& leg : own_legs)
      on_own_leg |= (end - leg).norm() < options.own_leg_radius;
    if (!on_own_leg) return PlaceEvidence::Occupied;
  }
  return PlaceEvidence::Vacated;
}

}  // namespace cicerone::people
