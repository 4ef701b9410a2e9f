#include "core/people/tracking_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cicerone::people {

double TrackingEvaluator::rmsPositionError() const {
  return tp_ ? std::sqrt(error_sq_sum_ / double(tp_)) : 0.0;
}

int TrackingEvaluator::identitySwitchesOf(int true_id) const {
  const auto it = history_.find(true_id);
  return it == history_.end() ? 0 : it->second.switches;
}

double TrackingEvaluator::trackedDistanceOf(int true_id) const {
  const auto it = history_.find(true_id);
  return it == history_.end() ? 0.0 : it->second.distance;
}

void TrackingEvaluator::add(const PeopleFrame& frame, const sensors::LaserScan& scan,
                            const sensors::GroundTruth& truth) {
  const geometry::Pose2 T_laser_map = (truth.robot * scan.T_base_laser).inverse();
  struct Truth {
    int id;
    Eigen::Vector2d position;  // laser frame
    bool visible;
    bool in_band;
    int legs_visible;
  };
  std::vector<Truth> people;
  for (const auto& p : truth.people) {
    Truth t{p.id, T_laser_map * p.position, false, false, 0};
    const double r = t.position.norm();
    t.in_band = r >= options_.min_range && r <= options_.max_range;
    const Eigen::Vector2d legs[2] = {T_laser_map * p.left_leg, T_laser_map * p.right_leg};
    int beams = 0, on_leg[2] = {0, 0};
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!scan.isValid(i)) continue;
      const Eigen::Vector2d q = scan.point(i).cast<double>();
      // Leg radii are at most 7 cm; the margin covers the laser noise.
      const bool a = (q - legs[0]).norm() < 0.1, b = (q - legs[1]).norm() < 0.1;
      beams += a || b;
      on_leg[0] += a;
      on_leg[1] += b;
      if (!keep_samples_ && beams >= options_.min_visible_beams) break;
    }
    t.visible = beams >= options_.min_visible_beams;
    t.legs_visible = int(on_leg[0] >= options_.min_visible_beams) + int(on_leg[1] >= options_.min_visible_beams);
    people.push_back(t);
  }
  std::vector<const TrackedPerson*> reported;
  for (const auto& p : frame.people)
    if (p.seen || frame.timestamp - p.last_seen <= options_.max_coast) reported.push_back(&p);

  // Correspondences as in the CLEAR MOT metrics (Bernardin & Stiefelhagen 2008): a true person
  // keeps the track she was matched to at the previous scan while it stays within the match
  // distance, and the rest are matched greedily, closest pairs first. (A second track on her,
  // now and then a little nearer, is then a false positive, not a switch every time it is.)
  std::vector<int> truth_match(people.size(), -1), report_match(reported.size(), -1);
  for (size_t a = 0; a < people.size(); ++a) {
    const auto it = history_.find(people[a].id);
    if (it == history_.end() || !it->second.matched_previous) continue;
    for (size_t b = 0; b < reported.size(); ++b)
      if (reported[b]->id == it->second.last_track && report_match[b] < 0 &&
          (people[a].position - reported[b]->position_laser).norm() < options_.match_distance) {
        truth_match[a] = int(b);
        report_match[b] = int(a);
        break;
      }
  }
  struct Pair {
    size_t truth, report;
    double d;
  };
  std::vector<Pair> pairs;
  for (size_t a = 0; a < people.size(); ++a)
    for (size_t b = 0; b < reported.size(); ++b) {
      const double d = (people[a].position - reported[b]->position_laser).norm();
      if (d < options_.match_distance) pairs.push_back({a, b, d});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
  for (const Pair& p : pairs) {
    if (truth_match[p.truth] >= 0 || report_match[p.report] >= 0) continue;
    truth_match[p.truth] = int(p.report);
    report_match[p.report] = int(p.truth);
  }
  for (size_t a = 0; a < people.size(); ++a) {
    const Truth& t = people[a];
    PersonHistory& h = history_[t.id];
    const Eigen::Vector2d world = truth.people[a].position;
    if (keep_samples_ && t.in_band && t.visible) {
      const bool m = truth_match[a] >= 0;
      samples_.push_back({scan.timestamp, t.id, t.position.norm(), truth.people[a].velocity.norm(), t.legs_visible,
                          m ? reported[size_t(truth_match[a])]->id : 0,
                          m ? (t.position - reported[size_t(truth_match[a])]->position_laser).norm() : 0.0,
                          t.position, m ? reported[size_t(truth_match[a])]->position_laser : Eigen::Vector2d::Zero(),
                          m ? reported[size_t(truth_match[a])]->leg_count : -1});
    }
    if (truth_match[a] >= 0) {
      const TrackedPerson& r = *reported[size_t(truth_match[a])];
      if (t.in_band) {
        ++tp_;
        const double e = (t.position - r.position_laser).norm();
        error_sum_ += e;
        error_sq_sum_ += e * e;
      }
      if (h.has_last && h.last_track != r.id) {
        ++h.switches;
        ++switches_;
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& q : truth.people)
          if (q.id != t.id) nearest = std::min(nearest, (q.position - world).norm());
        switch_list_.push_back({scan.timestamp, t.id, h.last_track, r.id, world, nearest});
      }
      h.last_track = r.id;
      h.has_last = true;
      if (h.has_position) {
        const double step = (world - h.last_position).norm();
        h.distance += step;
        tracked_distance_ += step;
      }
    } else if (t.in_band && t.visible) {
      ++fn_;
    }
    h.matched_previous = truth_match[a] >= 0;
    h.last_position = world;
    h.has_position = true;
  }
  for (size_t b = 0; b < reported.size(); ++b) {
    if (report_match[b] >= 0) continue;
    const double r = reported[b]->position_laser.norm();
    if (r >= options_.min_range && r <= options_.max_range) {
      ++fp_;
      false_positives_.push_back({scan.timestamp, reported[b]->id,
                                  T_laser_map.inverse() * reported[b]->position_laser});
    }
  }
}

TrackingEvaluator& TrackingEvaluator::operator+=(const TrackingEvaluator& other) {
  tp_ += other.tp_;
  fp_ += other.fp_;
  fn_ += other.fn_;
  error_sum_ += other.error_sum_;
  error_sq_sum_ += other.error_sq_sum_;
  switches_ += other.switches_;
  tracked_distance_ += other.tracked_distance_;
  false_positives_.insert(false_positives_.end(), other.false_positives_.begin(),
                          other.false_positives_.end());
  switch_list_.insert(switch_list_.end(), other.switch_list_.begin(), other.switch_list_.end());
  samples_.insert(samples_.end(), other.samples_.begin(), other.samples_.end());
  return *this;
}

}  // namespace cicerone::people
