#pragma once

#include <map>

#include "core/geometry/pose2.h"
#include "core/people/people_frame.h"
#include "core/sensors/ground_truth.h"
#include "core/sensors/laser_scan.h"

namespace cicerone::people {

struct TrackingEvaluatorOptions {
  double min_range = 0.5;  ///< m from the laser: the issue's 0.5–6 m band
  double max_range = 6.0;
  double match_distance = 0.5;  ///< m between a reported person and a true one
  /// A reported person unseen for longer than this is not reported (it is coasting).
  double max_coast = 0.2;
  /// A true person counts only when the scan shows her: this many beams end on her legs.
  int min_visible_beams = 2;
};

/// Scores tracking against ground truth, scan by scan: precision and recall of people in the
/// range band, position error, and identity switches per distance walked. Correspondences and
/// switches ("mismatches") as in the CLEAR MOT metrics (Bernardin & Stiefelhagen 2008): a true
/// person keeps the track matched to her at the previous scan while it is within the match
/// distance; a switch is her matched track changing from the last one she had.
class TrackingEvaluator {
 public:
  explicit TrackingEvaluator(TrackingEvaluatorOptions options = {}) : options_(options) {}

  /// `truth` at the scan's time (map frame); the frame's laser-frame positions are compared.
  void add(const PeopleFrame& frame, const sensors::LaserScan& scan,
           const sensors::GroundTruth& truth);

  /// Pools another run's scores into these (several seeds of one scene): counts, errors,
  /// switches and distances add up; per-person figures (identitySwitchesOf) stay this run's.
  TrackingEvaluator& operator+=(const TrackingEvaluator& other);

  long truePositives() const { return tp_; }
  long falsePositives() const { return fp_; }
  long falseNegatives() const { return fn_; }
  double precision() const { return tp_ + fp_ ? double(tp_) / double(tp_ + fp_) : 1.0; }
  double recall() const { return tp_ + fn_ ? double(tp_) / double(tp_ + fn_) : 1.0; }
  double meanPositionError() const { return tp_ ? error_sum_ / double(tp_) : 0.0; }
  double rmsPositionError() const;
  int identitySwitches() const { return switches_; }
  /// Metres walked by true people while they were matched (the denominator of switches/100 m).
  double trackedDistance() const { return tracked_distance_; }
  double switchesPer100m() const {
    return tracked_distance_ > 0 ? 100.0 * switches_ / tracked_distance_ : 0.0;
  }
  /// Identity switches of one true person (e.g. the curator, id 0).
  int identitySwitchesOf(int true_id) const;
  double trackedDistanceOf(int true_id) const;

  /// One identity switch: when and where a true person's matched track changed, and how near
  /// the nearest other true person was then (a swap with someone, or her track lost and a new
  /// one confirmed on her).
  struct IdentitySwitch {
    double timestamp;
    int true_id;
    int from_track, to_track;
    Eigen::Vector2d position;  ///< map frame
    double nearest_other;      ///< m between her centre and the nearest other person's (inf: none)
  };
  const std::vector<IdentitySwitch>& switchList() const { return switch_list_; }

  /// A reported person with nobody there, for telling what the tracker took for a person.
  struct FalsePositive {
    double timestamp;
    int track_id;
    Eigen::Vector2d position;  ///< map frame
  };
  const std::vector<FalsePositive>& falsePositiveList() const { return false_positives_; }

  /// One true person in the band at one scan, for telling where the misses and the error are.
  struct Sample {
    double timestamp;
    int true_id;
    double range;       ///< m from the laser
    double speed;       ///< m/s, hers
    int legs_visible;   ///< legs with at least min_visible_beams beams on them (0-2)
    int track_id;       ///< the reported person matched to her, 0: none
    double error;       ///< m, when matched
    Eigen::Vector2d truth_laser, report_laser;  ///< her centre and the matched report, laser frame
    int report_legs;    ///< legs the report's track took in this scan
  };
  /// Kept only with keepSamples(true).
  const std::vector<Sample>& samples() const { return samples_; }
  void keepSamples(bool keep) { keep_samples_ = keep; }

 private:
  struct PersonHistory {
    int last_track = 0;
    bool has_last = false;
    bool matched_previous = false;  ///< matched to last_track at the previous scan
    Eigen::Vector2d last_position = Eigen::Vector2d::Zero();
    bool has_position = false;
    int switches = 0;
    double distance = 0.0;
  };
  TrackingEvaluatorOptions options_;
  long tp_ = 0, fp_ = 0, fn_ = 0;
  std::vector<FalsePositive> false_positives_;
  std::vector<IdentitySwitch> switch_list_;
  double error_sum_ = 0.0, error_sq_sum_ = 0.0;
  int switches_ = 0;
  double tracked_distance_ = 0.0;
  std::map<int, PersonHistory> history_;
  bool keep_samples_ = false;
  std::vector<Sample> samples_;
};

}  // namespace cicerone::people
