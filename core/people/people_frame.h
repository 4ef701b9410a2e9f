#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/people/leg_candidate.h"
#include "core/sensors/timestamp.h"

namespace cicerone::people {

/// One confirmed person as the tracker believes it after a scan.
struct TrackedPerson {
  int id = 0;  ///< stable identity, 1, 2, ... in order of confirmation
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        ///< odom frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();        ///< odom frame, over ground (m/s)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< of position, odom frame
  Eigen::Vector2d position_laser = Eigen::Vector2d::Zero();  ///< in this scan's laser frame
  /// Velocity over ground with its axes in this scan's laser frame (robot motion removed).
  Eigen::Vector2d velocity_laser = Eigen::Vector2d::Zero();
  bool seen = false;                            ///< legs of it were found in this very scan
  double last_seen = 0.0;                       ///< timestamp of the last scan that saw it
  int leg_count = 0;                            ///< legs found in this scan (0, 1 or 2)
  /// The first leg_count entries are valid (the others zero: Eigen leaves `{}` uninitialised).
  std::array<Eigen::Vector2d, 2> legs_laser{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

/// What the leg detector and tracker produce for one scan: what the views draw and the follow
/// controller uses.
struct PeopleFrame {
  sensors::Timestamp timestamp = 0.0;
  geometry::Pose2 T_odom_laser;             ///< where the laser was (ego-motion)
  std::vector<LegCandidate> candidates;     ///< every leg-shaped interval, laser frame
  std::vector<Eigen::Vector2d> legs_laser;  ///< candidates taken by confirmed people
  std::vector<TrackedPerson> people;        ///< confirmed people only
  /// What the tracker measured of a person at one scan: her legs' midpoint (or the one leg
  /// seen), odom frame.
  struct Measurement {
    sensors::Timestamp t = 0.0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    int leg_count = 0;
  };
  /// People confirmed (or given back a lost identity) in this scan, with what was measured of
  /// their track at the earlier scans that saw it before, oldest first. A live reader cannot
  /// use them; an offline one (OfflineTracks) reports her at those scans too.
  struct Backlog {
    int id = 0;
    std::vector<Measurement> samples;
  };
  std::vector<Backlog> newly_confirmed;

  const TrackedPerson* find(int id) const {
    for (const auto& p : people)
      if (p.id == id) return &p;
    return nullptr;
  }
};

}  // namespace cicerone::people
