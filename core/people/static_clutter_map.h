#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>

#include "core/geometry/pose2.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct StaticClutterOptions {
  double cell = 0.15;        ///< m, grid cell (odom frame)
  double static_time = 0.7;  ///< s a cell must hold leg-shaped returns to count as static
  double max_gap =
      1.0;  ///< s without a return that still continues a cell's streak (thin legs flicker)
  double memory = 30.0;  ///< s a cell is remembered after it was last seen
  /// m between neighbouring beams at a cell for it to be forgotten when seen through (a 3 cm
  /// chair leg falls between beams farther apart).
  double max_beam_gap = 0.02;
};

/// Places (odom frame) where leg-shaped returns have stayed put: chair and table legs, easels,
/// door frames. No new person is born there, so static clutter never becomes one, however its
/// candidates flicker between neighbouring legs; a person who stood there is found again as soon
/// as her legs move away. A walking leg is planted for well under a second, so cells under
/// walking people do not become static.
class StaticClutterMap {
 public:
  explicit StaticClutterMap(StaticClutterOptions options = {}) : options_(options) {}

  /// A leg-shaped return at p (not taken by a confirmed person) at time t.
  void observe(const Eigen::Vector2d& p, double t);
  /// Marks p static at once (a candidate that stood still).
  void markStatic(const Eigen::Vector2d& p, double t);
  /// True when p or a neighbouring cell is static clutter.
  bool isStatic(const Eigen::Vector2d& p, double t) const;
  /// Forgets the places this scan (laser at T_odom_laser) sees through: what stood there has
  /// gone (a visitor who stood at a painting), and the next person to stand there is a person.
  void forgetSeenThrough(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_laser);
  void expire(double t);
  void clear() { cells_.clear(); }
  std::size_t size() const { return cells_.size(); }

 private:
  struct Cell {
    double first = 0.0;  ///< start of the current streak
    double last = 0.0;
  };
  std::int64_t key(int ix, int iy) const {
    return (std::int64_t(ix) << 32) ^ std::int64_t(std::uint32_t(iy));
  }
  StaticClutterOptions options_;
  std::unordered_map<std::int64_t, Cell> cells_;
};

}  // namespace cicerone::people
