#pragma once

#include <deque>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/people/heading_refiner.h"
#include "core/people/kalman_track.h"
#include "core/people/leg_detector.h"
#include "core/people/people_frame.h"
#include "core/people/persistent_returns.h"
#include "core/people/static_clutter_map.h"
#include "core/people/vacated_space.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct PeopleTrackerOptions {
  LegDetectorOptions detector;
  double gate = 0.45;     ///< m, a leg this far from a person's predicted centre can be hers
  double max_gate = 1.0;  ///< m, the gate grows with uncertainty while coasting
  double max_leg_separation = 0.75;  ///< m between the two legs of one person (a long stride)
  double birth_pair_distance = 0.5;  ///< m, two new legs this close are born as one person
  /// m between the two legs of a not yet confirmed person (0.5 m keeps two table legs 0.7 m
  /// apart from passing for one person, but loses walkers in mid-stride: see docs/people.md).
  double tentative_leg_separation = 0.75;
  /// ... and up to this (a brisk walker's longest step, feet 0.7-0.9 m apart at 1.1-1.5 m/s)
  /// when the two legs' midpoint is within stride_midpoint_tolerance of where the newcomer is
  /// predicted: a pair that straddles her, not a neighbour's leg. (Without it a visitor walking
  /// by at 1.1 m/s split into two tracks, one per leg, and was never confirmed.)
  double max_stride_separation = 0.9;
  double stride_midpoint_tolerance = 0.15;
  double no_birth_near_person = 0.7;  ///< m, no new person this close to a confirmed one
  /// m between the feet of someone standing: a confirmed person standing still (slower than
  /// min_speed) with one leg found takes a static-clutter candidate this near it as her other
  /// leg (0: never).
  double standing_stance = 0.35;
  /// Leg continuity: a candidate within this of where one of a person's legs was at the scan
  /// before (carried on between standing still and swinging at twice her speed) is that leg,
  /// however far her centre is. A leg a stride from her centre is nearer to another person's
  /// predicted centre when that person walks up to her, and nearest-centre association gave it
  /// away (room E's crossing, docs/people.md "Session 19"). 0: centre distance only.
  double leg_gate = 0.2;
  double leg_memory = 0.25;  ///< s: legs seen longer ago than this are no guide
  double accel_sigma = 2.5;           ///< m/s², how abruptly people change velocity
  double two_leg_sigma = 0.06;        ///< m, measurement noise of a leg pair's midpoint
  double one_leg_sigma = 0.16;        ///< m, of one leg (the other one may be a stride away)
  /// The lone-leg model: a leg seen alone with a sliver of something just behind it beside it
  /// (her other leg, too narrow to pass for one) and nothing nearer the laser next to it: her
  /// centre is then farther along the beam, not at the leg. Measured on four recorded museum tours
  /// (1,457 such lone legs of confirmed people): 0.185 m beyond the leg (sd 0.11 m), sd 0.065 m
  /// across the beam; the other lone legs (947) average 0.07 m beyond (sd 0.14 m) and keep
  /// one_leg_sigma. On 15 recorded tours, tracked again scan by scan (`people --online`), it
  /// cuts the mean position error from 0.057 to 0.051 m; the identity switches move within
  /// their noise. Off by default: in closed loop the curator's switches double (docs/people.md,
  /// "Session 17").
  bool lone_leg_model = false;
  double one_leg_centre_behind = 0.185;  ///< m beyond the leg, along the beam
  double one_leg_sigma_along = 0.11;     ///< m, along the beam
  double one_leg_sigma_across = 0.065;   ///< m, across it
  // Motion confirmation (§3.1): a candidate becomes a person when it moves at a leg's speed.
  double min_speed = 0.2;           ///< m/s, the paper's lower leg speed
  double max_speed = 1.5;           ///< m/s, mean over the window (a swing leg is faster)
  double motion_window = 0.6;       ///< s over which the mean speed is measured
  double min_displacement = 0.15;   ///< m over that window, well above the detector's jitter
  /// A candidate is confirmed only when the current scan sees through a place one of its legs
  /// held at the start of the window (ego-motion artefacts leave their legs where they were).
  bool require_vacated = true;
  VacatedSpaceOptions vacated;
  double vacated_age = 0.2;  ///< s: places held at least this long ago are checked
  /// m from the laser within which a candidate may become a person (or take a lost identity).
  /// Farther, legs get one or two beams (0.5 degrees is 6 cm at 7 m): the legs of a chair seen
  /// through a door, hidden in turn by the door frame as the robot turns, pass for a leg pair
  /// on the move. People already confirmed are tracked as far as the detector sees legs.
  double max_birth_range = 6.0;
  int min_samples = 6;  ///< measurements within the window before a candidate can be confirmed
  int min_hits = 4;                 ///< scans that saw a candidate before it can be confirmed
  double tentative_timeout = 0.35;  ///< s unseen before a candidate is dropped
  /// s a confirmed person may stay unseen (one leg behind the other, behind a pillar) and keep
  /// the identity; the issue asks for 1 s.
  double occlusion_timeout = 1.5;
  /// Two confirmed people closer than this are one person tracked twice: the younger goes.
  double duplicate_distance = 0.25;
  StaticClutterOptions clutter;
  // Re-identification: a person who was lost (occluded for longer than occlusion_timeout, or
  // split in two tracks when she turned sharply) and reappears where she could have walked
  // keeps her identity. FOLLOW waits for that identity, so a curator who stepped behind a door
  // frame for a few seconds is followed again when she is back in view.
  double reid_time = 10.0;        ///< s a lost identity is remembered
  double reid_radius = 0.5;       ///< m around her predicted position, at once
  double reid_growth = 0.5;       ///< m per s unseen that the region grows
  double reid_max_radius = 1.2;   ///< m
  double reid_predict = 1.0;      ///< s her last velocity is carried on
  /// Scans that must see a candidate before it takes a lost identity without walking first
  /// (she may stand and wait for the robot).
  int reacquire_hits = 3;
  /// A track whose legs stand where the laser has had returns since before she was last seen,
  /// farther than this from where she was (m), never takes her identity: it was there while she
  /// was elsewhere (a pedestal's corner, a chair). See PersistentReturns.
  double reid_not_there_before = 0.5;
  PersistentReturnsOptions returns;
  /// A confirmed person never takes a leg-shaped return whose place has been returning steadily
  /// for at least this long (s) and was farther than `elsewhere` from her when it began: the
  /// door jamb she walks past was there before she came near it. (Another walker's legs may
  /// have crossed the place a moment before hers: hence the long streak and the wide margin.)
  double older_than_her = 2.0;
  double elsewhere = 1.0;  ///< m from the return's place that makes her "elsewhere" then
  double path_step = 0.25;    ///< s between remembered positions of a track
  double path_memory = 15.0;  ///< s of them kept
  double tentative_memory = 5.0;  ///< s of a tentative track's positions kept for the backlog
  /// Correct odometry's heading by aligning consecutive scans (wheel slip while turning).
  bool refine_heading = true;
  HeadingRefinerOptions heading;
};

/// Leg detection plus multi-person tracking: one Kalman filter per person in the odom frame
/// (so the robot's own motion is compensated before motion is judged), gated nearest-neighbour
/// association of legs to people, motion-confirmed births, deaths after an occlusion timeout.
/// Leg-shaped things that never move (chair and table legs, easels, door frames) stay
/// unconfirmed candidates and never become people.
class PeopleTracker {
 public:
  explicit PeopleTracker(PeopleTrackerOptions options = {});

  /// Processes one scan taken at base pose `T_odom_base` (odometry) and returns the frame.
  /// The frame's T_odom_laser is odometry's pose with the heading refined against the previous
  /// scan: people's odom positions are in that frame (use it, not odometry, to compare).
  const PeopleFrame& update(const sensors::LaserScan& scan, const geometry::Pose2& T_odom_base);
  const PeopleFrame& frame() const { return frame_; }
  void reset();
  /// Keeps identity `id` (0: none) remembered for re-identification however long she is unseen,
  /// until called again: while the robot looks around at a node she is out of the laser's view
  /// for longer than reid_time, and FOLLOW must find her as herself afterwards.
  void holdIdentity(int id) { held_id_ = id; }
  const PeopleTrackerOptions& options() const { return options_; }
  const StaticClutterMap& clutter() const { return clutter_; }

 private:
  struct Track {
    int key = 0;  ///< internal
    int id = 0;   ///< public identity, 0 while tentative
    KalmanTrack kf;
    double born = 0.0;
    double last_seen = 0.0;
    int hits = 0;
    bool seen = false;
    int leg_count = 0;
    std::array<Eigen::Vector2d, 2> legs{};  ///< odom frame
    std::array<int, 2> leg_candidates{-1, -1};  ///< this scan's candidates they came from
    std::array<Eigen::Vector2d, 2> seen_legs{};  ///< legs at the last scan that saw it
    int seen_leg_count = 0;
    struct Sample {
      double t;
      Eigen::Vector2d centre;
      std::array<Eigen::Vector2d, 2> legs;
      int leg_count;
    };
    std::deque<Sample> history;  ///< measurements within the motion window
    Eigen::Vector2d seen_position = Eigen::Vector2d::Zero();  ///< filter state at last_seen
    Eigen::Vector2d seen_velocity = Eigen::Vector2d::Zero();
    /// Where it was, every path_step seconds over the last path_memory: to tell whether a
    /// place that has been returning the laser for a while was hers then.
    std::deque<std::pair<double, Eigen::Vector2d>> path;
    /// Its measurements at the scans that saw it while it was tentative (the frame's backlog
    /// once it is confirmed), the last tentative_memory seconds of them.
    std::deque<PeopleFrame::Measurement> tentative_path;
    double confirmed_at = 0.0;  ///< when it became a person
    Eigen::Vector2d confirmed_position = Eigen::Vector2d::Zero();
  };
  struct LostPerson {
    int id;
    Eigen::Vector2d position, velocity;  ///< odom frame, at her last sighting
    double last_seen;
  };
  void associate(bool confirmed_pass, double t);
  void confirm(Track& track, double t);
  void rememberTentative(Track& track, double t, const Eigen::Vector2d& z) const;
  double gateOf(const Track& track) const;
  /// How far candidate c is from `track` for association: from its predicted centre, or, when
  /// it is within leg_gate of where one of its legs just was, from that leg; +inf outside the gate.
  double pairingDistance(const Track& track, int c, double t) const;
  /// What this scan measured of track's centre (its legs' midpoint, or where a lone leg puts
  /// it) and the measurement's covariance.
  void measurement(const Track& track, Eigen::Vector2d& z, Eigen::Matrix2d& R) const;
  /// True when candidate c, a leg seen alone, has her other leg just behind it: a sliver
  /// within a stride farther than it beside it, and nothing nearer the laser next to it.
  bool otherLegBehind(int c) const;
  /// True when every leg of `track` stands where returns began before `since` (she was last
  /// seen then, at `her`) and away from her: something already there, not her.
  bool wasThereBefore(const Track& track, double since, const Eigen::Vector2d& her, double t) const;
  /// True when candidate c's place began returning while `track` was elsewhere (see
  /// older_than_her).
  bool predatesHerThere(const Track& track, int c, double t) const;
  bool leftAPlaceEmpty(const Track& track) const;
  /// The identity a newly confirmed track takes over (0: none), removed from the lost list or
  /// from the coasting track that held it.
  int reidentify(const Track& track, double t);
  /// Distance to where a person last seen at `position` with `velocity` at `last_seen` could
  /// be now, relative to the re-identification radius (< 1: inside).
  double reidDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& position,
                      const Eigen::Vector2d& velocity, double last_seen, double t) const;

  PeopleTrackerOptions options_;
  LegDetector detector_;
  PeopleFrame frame_;
  std::vector<Track> tracks_;
  std::vector<LostPerson> lost_;
  StaticClutterMap clutter_;
  PersistentReturns returns_;
  int held_id_ = 0;
  HeadingRefiner heading_;
  std::vector<Eigen::Vector2d> candidates_odom_;
  const sensors::LaserScan* scan_ = nullptr;  ///< the scan being processed, during update()
  geometry::Pose2 T_laser_odom_;
  mutable std::vector<Eigen::Vector2d> own_legs_scratch_;
  std::vector<int> owner_;    ///< per candidate: index into tracks_, or -1
  std::vector<bool> static_;  ///< per candidate: on static clutter
  std::vector<double> candidate_since_;  ///< per candidate: PersistentReturns::intervalHeldSince
  double last_time_ = 0.0;
  bool has_time_ = false;
  int next_key_ = 1;
  int next_id_ = 1;
};

}  // namespace cicerone::people
