#include "core/people/people_tracker.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <cmath>

#include "core/geometry/segment.h"

namespace cicerone::people {
namespace {

struct Pairing {
  int track;
  int candidate;
  double distance;
};

}  // namespace

PeopleTracker::PeopleTracker(PeopleTrackerOptions options)
    : options_(options),
      detector_(options.detector),
      clutter_(options.clutter),
      returns_(options.returns),
      heading_(options.heading) {}

void PeopleTracker::reset() {
  tracks_.clear();
  lost_.clear();
  clutter_.clear();
  returns_.clear();
  heading_.reset();
  frame_ = {};
  has_time_ = false;
}

double PeopleTracker::gateOf(const Track& track) const {
  // The gate widens with the position uncertainty, so a person coasting behind a pillar can
  // be picked up again where she reappears.
  const Eigen::Matrix2d P = track.kf.positionCovariance();
  const double largest =
      0.5 * (P.trace() + std::sqrt(std::pow(P(0, 0) - P(1, 1), 2) + 4.0 * P(0, 1) * P(0, 1)));
  return std::min(options_.gate + 1.5 * std::sqrt(std::max(largest, 0.0)), options_.max_gate);
}

double PeopleTracker::pairingDistance(const Track& tr, int c, double t) const {
  const Eigen::Vector2d& pc = candidates_odom_[size_t(c)];
  const double centre = (pc - tr.kf.position()).norm();
  double leg = std::numeric_limits<double>::infinity();
  const double since = t - tr.last_seen;
  if (options_.leg_gate > 0.0 && since <= options_.leg_memory) {
    // A leg stands (stance) or swings at about twice her speed: it is now on the segment from
    // where it was to where a swing would have taken it.
    const Eigen::Vector2d swing = 2.0 * since * tr.kf.velocity();
    for (int l = 0; l < tr.seen_leg_count; ++l)
      leg = std::min(leg, geometry::Segment2{tr.seen_legs[size_t(l)], tr.seen_legs[size_t(l)] + swing}.distanceTo(pc));
  }
  if (leg <= options_.leg_gate) return std::min(leg, centre);
  return centre < gateOf(tr) ? centre : std::numeric_limits<double>::infinity();
}

void PeopleTracker::measurement(const Track& tr, Eigen::Vector2d& z, Eigen::Matrix2d& R) const {
  if (tr.leg_count == 2) {
    z = 0.5 * (tr.legs[0] + tr.legs[1]);
    R = options_.two_leg_sigma * options_.two_leg_sigma * Eigen::Matrix2d::Identity();
    return;
  }
  const Eigen::Vector2d beam = tr.legs[0] - frame_.T_odom_laser.translation();
  const double range = beam.norm();
  if (!options_.lone_leg_model || !(range > 1e-6) || !otherLegBehind(tr.leg_candidates[0])) {
    z = tr.legs[0];
    R = options_.one_leg_sigma * options_.one_leg_sigma * Eigen::Matrix2d::Identity();
    return;
  }
  const Eigen::Vector2d along = beam / range, across(-along.y(), along.x());
  z = tr.legs[0] + options_.one_leg_centre_behind * along;
  const double a2 = options_.one_leg_sigma_along * options_.one_leg_sigma_along;
  const double c2 = options_.one_leg_sigma_across * options_.one_leg_sigma_across;
  R = a2 * along * along.transpose() + c2 * across * across.transpose();
}

bool PeopleTracker::otherLegBehind(int c) const {
  if (c < 0 || !scan_) return false;
  const LegCandidate& cand = frame_.candidates[size_t(c)];
  const double r = cand.position.norm();
  const double stride = options_.max_leg_separation;
  const int n = int(scan_->ranges.size());
  // How much farther than the leg the laser reaches at beam i (+inf: nothing, or no beam).
  const auto beyond = [&](int i) {
    if (i < 0 || i >= n || !scan_->isValid(size_t(i))) return std::numeric_limits<double>::infinity();
    return double(scan_->ranges[size_t(i)]) - r;
  };
  // Her other leg peeps out beside this one, a little farther: a sliver too narrow for a leg.
  const double left = beyond(cand.first_beam - 1), right = beyond(cand.last_beam + 1);
  if (!((left > 0.0 && left < stride) || (right > 0.0 && right < stride))) return false;
  // And nothing beside it stands nearer the laser, hiding it instead (by more than the
  // laser's noise and a leg's curvature).
  constexpr double kInFront = 0.05;
  if (!(r > stride) || !(scan_->angle_increment > 0.0f)) return false;
  const int reach = int(std::ceil(std::asin(stride / r) / double(scan_->angle_increment)));
  for (int k = 1; k <= reach; ++k)
    if (beyond(cand.first_beam - k) < -kInFront || beyond(cand.last_beam + k) < -kInFront) return false;
  return true;
}

namespace {
constexpr int kNewcomerHits = 2;  // scans that give a new track a velocity
/// s two tracks must both have been seen for to be two people (one scan may see both
/// when her legs move from an overshooting filter to a new track).
constexpr double kSeenTogether = 0.15;
}  // namespace

void PeopleTracker::associate(bool confirmed_pass, double t) {
  std::vector<Pairing> pairs;
  // Static clutter is nobody's leg: a person walking past a chair must not carry its leg away.
  // (Her own legs never feed the clutter map, so she may stand as long as she likes.)
  static_.assign(candidates_odom_.size(), false);
  for (size_t c = 0; c < candidates_odom_.size(); ++c)
    static_[c] = owner_[c] < 0 && clutter_.isStatic(candidates_odom_[c], t);
  // Confirmed people choose first, but not a leg that a newcomer (a walker not yet confirmed,
  // seen in a few scans and on the move: not a chair) is nearer to: a visitor walking between the robot
  // and the curator, hiding her, must not lend her track his legs.
  // (Only the legs he would take himself: a person has two, so a leg of hers beyond his two
  // nearest is hers to take even when it is nearer his centre than hers.)
  std::vector<double> newcomer(candidates_odom_.size(), std::numeric_limits<double>::infinity());
  if (confirmed_pass)
    for (const Track& tr : tracks_)
      if (tr.id == 0 && tr.hits >= kNewcomerHits && tr.kf.velocity().norm() >= options_.min_speed) {
        // His nearest and second-nearest candidates (no second when the nearest is both legs).
        int first = -1, second = -1;
        double d_first = std::numeric_limits<double>::infinity(), d_second = d_first;
        for (int c = 0; c < int(candidates_odom_.size()); ++c) {
          if (static_[size_t(c)]) continue;
          const double d = pairingDistance(tr, c, t);
          if (d < d_first) {
            second = first, d_second = d_first;
            first = c, d_first = d;
          } else if (d < d_second) {
            second = c, d_second = d;
          }
        }
        if (first < 0) continue;
        newcomer[size_t(first)] = std::min(newcomer[size_t(first)], d_first);
        if (second >= 0 && !frame_.candidates[size_t(first)].both_legs)
          newcomer[size_t(second)] = std::min(newcomer[size_t(second)], d_second);
      }
  for (int k = 0; k < int(tracks_.size()); ++k) {
    const Track& tr = tracks_[size_t(k)];
    if ((tr.id > 0) != confirmed_pass) continue;
    for (int c = 0; c < int(candidates_odom_.size()); ++c) {
      if (owner_[size_t(c)] >= 0) continue;
      if (static_[size_t(c)]) continue;
      if (confirmed_pass && predatesHerThere(tr, c, t)) continue;
      const double d = pairingDistance(tr, c, t);
      if (confirmed_pass && newcomer[size_t(c)] < d) continue;
      if (std::isfinite(d)) pairs.push_back({k, c, d});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pairing& a, const Pairing& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.candidate < b.candidate);
  });
  for (const Pairing& pr : pairs) {
    if (owner_[size_t(pr.candidate)] >= 0) continue;
    Track& tr = tracks_[size_t(pr.track)];
    const LegCandidate& cand = frame_.candidates[size_t(pr.candidate)];
    const Eigen::Vector2d& c = candidates_odom_[size_t(pr.candidate)];
    if (tr.leg_count >= 2) continue;
    const double separation =
        tr.id > 0 ? options_.max_leg_separation : options_.tentative_leg_separation;
    if (tr.leg_count == 1) {
      if (cand.both_legs) continue;
      const double apart = (tr.legs[0] - c).norm();
      // (Only for a newcomer: a confirmed person's second leg that far away may be a door
      // jamb she walks past, and her track would stay on it.)
      const bool straddles = tr.id == 0 && apart <= options_.max_stride_separation &&
                             (0.5 * (tr.legs[0] + c) - tr.kf.position()).norm() <= options_.stride_midpoint_tolerance;
      if (apart > separation && !straddles) continue;
    }
    owner_[size_t(pr.candidate)] = pr.track;
    tr.leg_candidates[size_t(tr.leg_count)] = pr.candidate;
    tr.legs[size_t(tr.leg_count++)] = c;
    if (cand.both_legs) tr.legs[size_t(tr.leg_count++)] = c;
  }
  if (!confirmed_pass || !(options_.standing_stance > 0.0)) return;
  // A confirmed person standing still with one leg found: her other leg may stand where the
  // clutter map saw leg-shaped returns keep still (a visitor stood there a moment ago, within
  // the map's cell), so static clutter a stance from her leg may be her second leg. (Not while
  // she walks: a walker passing a chair must not carry its leg away.)
  pairs.clear();
  for (int k = 0; k < int(tracks_.size()); ++k) {
    const Track& tr = tracks_[size_t(k)];
    if (tr.id == 0 || tr.leg_count != 1 || tr.kf.velocity().norm() >= options_.min_speed) continue;
    for (int c = 0; c < int(candidates_odom_.size()); ++c) {
      if (owner_[size_t(c)] >= 0 || !static_[size_t(c)] || frame_.candidates[size_t(c)].both_legs) continue;
      const double apart = (candidates_odom_[size_t(c)] - tr.legs[0]).norm();
      if (apart <= options_.standing_stance) pairs.push_back({k, c, apart});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pairing& a, const Pairing& b) { return a.distance < b.distance; });
  for (const Pairing& pr : pairs) {
    Track& tr = tracks_[size_t(pr.track)];
    if (owner_[size_t(pr.candidate)] >= 0 || tr.leg_count != 1) continue;
    owner_[size_t(pr.candidate)] = pr.track;
    tr.leg_candidates[1] = pr.candidate;
    tr.legs[size_t(tr.leg_count++)] = candidates_odom_[size_t(pr.candidate)];
  }
}

bool PeopleTracker::leftAPlaceEmpty(const Track& tr) const {
  if (!scan_) return false;
  // Her legs now: her own, and any leg-shaped return within a stride of her (the other leg,
  // which may hide her old place when she walks towards the laser).
  std::vector<Eigen::Vector2d>& own = own_legs_scratch_;
  own.clear();
  for (int l = 0; l < tr.leg_count; ++l) own.push_back(T_laser_odom_ * tr.legs[size_t(l)]);
  for (size_t c = 0; c < candidates_odom_.size(); ++c)
    if ((candidates_odom_[c] - tr.kf.position()).norm() < options_.max_leg_separation)
      own.push_back(frame_.candidates[c].position);
  const std::span<const Eigen::Vector2d> own_legs(own);
  // Any place she stood a moment ago will do: her first legs may have been a door jamb's.
  const double now = tr.history.back().t;
  for (const auto& sample : tr.history) {
    if (now - sample.t < options_.vacated_age) break;
    for (int l = 0; l < sample.leg_count; ++l)
      if (placeEvidence(*scan_, T_laser_odom_ * sample.legs[size_t(l)], own_legs,
                        options_.vacated) == PlaceEvidence::Vacated)
        return true;
  }
  return false;
}

double PeopleTracker::reidDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& position,
                                   const Eigen::Vector2d& velocity, double last_seen,
                                   double t) const {
  const double unseen = std::max(0.0, t - last_seen);
  const Eigen::Vector2d predicted = position + velocity * std::min(unseen, options_.reid_predict);
  const double radius =
      std::min(options_.reid_radius + options_.reid_growth * unseen, options_.reid_max_radius);
  // Where she was last seen counts as much as where she was heading: she may have stopped.
  return std::min((p - predicted).norm(), (p - position).norm()) / radius;
}

bool PeopleTracker::wasThereBefore(const Track& tr, double since, const Eigen::Vector2d& her,
                                   double t) const {
  if (tr.leg_count == 0) return false;
  for (int l = 0; l < tr.leg_count; ++l) {
    const Eigen::Vector2d& leg = tr.legs[size_t(l)];
    if ((leg - her).norm() <= options_.reid_not_there_before) return false;
    // A small margin: the scan that last saw her may also be the first to hit the place.
    if (returns_.heldSince(leg, t) >= since - 0.3) return false;
  }
  return true;
}

bool PeopleTracker::predatesHerThere(const Track& tr, int c, double t) const {
  const double since = candidate_since_[size_t(c)];
  if (!(t - since >= options_.older_than_her) || tr.path.empty()) return false;
  // Where she was when the place began returning (or, for a younger track, when it was born).
  const auto at = std::find_if(tr.path.begin(), tr.path.end(), [&](const auto& s) { return s.first >= since; });
  if (at == tr.path.end()) return false;
  const bool veto = (at->second - candidates_odom_[size_t(c)]).norm() > options_.elsewhere;
  return veto;
}

int PeopleTracker::reidentify(const Track& tr, double t) {
  const Eigen::Vector2d p = tr.kf.position();
  double best = 1.0;
  int best_lost = -1, best_track = -1;
  for (int k = 0; k < int(lost_.size()); ++k) {
    const LostPerson& l = lost_[size_t(k)];
    if (wasThereBefore(tr, l.last_seen, l.position, t)) continue;
    if (l.last_seen > tr.born + kSeenTogether) continue;  // seen at the same time as this track: not her
    const double d = reidDistance(p, l.position, l.velocity, l.last_seen, t);
    if (d < best) best = d, best_lost = k, best_track = -1;
  }
  // A confirmed person unseen in this scan whose legs a new track took (she turned sharply and
  // her filter overshot): the new track is her.
  for (int k = 0; k < int(tracks_.size()); ++k) {
    const Track& o = tracks_[size_t(k)];
    if (o.id == 0 || o.seen || &o == &tr) continue;
    if (wasThereBefore(tr, o.last_seen, o.seen_position, t)) continue;
    if (o.last_seen > tr.born + kSeenTogether) continue;  // both seen together: two people
    const double d = reidDistance(p, o.seen_position, o.seen_velocity, o.last_seen, t);
    if (d < best) best = d, best_track = k, best_lost = -1;
  }
  if (best_lost >= 0) {
    const int id = lost_[size_t(best_lost)].id;
    lost_.erase(lost_.begin() + best_lost);
    return id;
  }
  if (best_track >= 0) {
    Track& o = tracks_[size_t(best_track)];
    const int id = o.id;
    o.id = 0;
    o.last_seen = -1e300;  // removed below
    return id;
  }
  return 0;
}

void PeopleTracker::rememberTentative(Track& tr, double t, const Eigen::Vector2d& z) const {
  tr.tentative_path.push_back({t, z, tr.leg_count});
  while (t - tr.tentative_path.front().t > options_.tentative_memory) tr.tentative_path.pop_front();
}

void PeopleTracker::confirm(Track& tr, double t) {
  if (tr.id > 0) return;
  if ((T_laser_odom_ * tr.kf.position()).norm() > options_.max_birth_range) return;
  // A candidate standing on static clutter is dropped (a person standing there is found again
  // when she walks away).
  // (All of its legs: a walker's planted foot may stand long enough to look static. And not
  // one that has left a place empty: a visitor walking past a chair may put her foot in the
  // chair's cell, which her leg, hiding the chair's, keeps "held".)
  bool on_clutter = tr.leg_count > 0;
  for (int l = 0; l < tr.leg_count; ++l) on_clutter &= clutter_.isStatic(tr.legs[size_t(l)], t);
  on_clutter = on_clutter && !leftAPlaceEmpty(tr);
  if (on_clutter) {
    tr.last_seen = -1e300;  // removed below
    return;
  }
  // A lost person seen again where she could be keeps her identity without walking first.
  if (tr.hits >= options_.reacquire_hits) {
    if (const int id = reidentify(tr, t)) {
      tr.id = id;
      tr.confirmed_at = t;
      tr.confirmed_position = tr.kf.position();
      return;
    }
  }
  if (int(tr.history.size()) < options_.min_samples || tr.hits < options_.min_hits) return;
  const double span = tr.history.back().t - tr.history.front().t;
  if (span < 0.8 * options_.motion_window) return;
  // Means of the window's thirds: a person walks steadily one way, while a candidate that
  // flickers between one and two legs, or between neighbouring chair and table legs, jitters
  // without travelling.
  Eigen::Vector2d m[3] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                          Eigen::Vector2d::Zero()};
  double tm[3] = {0, 0, 0};
  int n[3] = {0, 0, 0};
  const size_t count = tr.history.size();
  for (size_t i = 0; i < count; ++i) {
    const size_t k = std::min<size_t>(2, 3 * i / count);
    m[k] += tr.history[i].centre;
    tm[k] += tr.history[i].t;
    ++n[k];
  }
  for (int k = 0; k < 3; ++k) {
    m[k] /= double(n[k]);
    tm[k] /= double(n[k]);
  }
  const Eigen::Vector2d d1 = m[1] - m[0], d2 = m[2] - m[1];
  const double displacement = (m[2] - m[0]).norm();
  const double speed = displacement / std::max(tm[2] - tm[0], 1e-3);
  const double step = 0.25 * options_.min_displacement;
  const bool steady =
      d1.norm() >= step && d2.norm() >= step && d1.dot(d2) > 0.5 * d1.norm() * d2.norm();
  // And one leg itself has moved (§3.1: a leg-shaped region displaced at a leg's speed): a pair
  // of table legs whose midpoint wanders as one or the other is seen has no such leg.
  double leg_moved = 0.0;
  const auto& last = tr.history.back();
  for (int a = 0; a < last.leg_count; ++a) {
    double nearest = 1e9;
    for (size_t i = 0; i < std::max<size_t>(1, count / 3); ++i)
      for (int b = 0; b < tr.history[i].leg_count; ++b)
        nearest = std::min(nearest, (last.legs[size_t(a)] - tr.history[i].legs[size_t(b)]).norm());
    leg_moved = std::max(leg_moved, nearest);
  }
  if (steady && leg_moved >= options_.min_displacement &&
      displacement >= options_.min_displacement && speed >= options_.min_speed &&
      speed <= options_.max_speed && (!options_.require_vacated || leftAPlaceEmpty(tr))) {
    const int id = reidentify(tr, t);
    tr.id = id ? id : next_id_++;
    tr.confirmed_at = t;
    tr.confirmed_position = tr.kf.position();
  }
}

const PeopleFrame& PeopleTracker::update(const sensors::LaserScan& scan,
                                         const geometry::Pose2& T_odom_base) {
  const double t = scan.timestamp;
  if (has_time_ && t < last_time_) reset();  // time went backwards: a new log or a restart
  const double dt = has_time_ ? t - last_time_ : 0.0;
  has_time_ = true;
  last_time_ = t;

  frame_.timestamp = t;
  frame_.T_odom_laser = T_odom_base * scan.T_base_laser;
  if (options_.refine_heading) frame_.T_odom_laser = heading_.refine(scan, frame_.T_odom_laser);
  T_laser_odom_ = frame_.T_odom_laser.inverse();
  returns_.observe(scan, frame_.T_odom_laser);
  clutter_.forgetSeenThrough(scan, frame_.T_odom_laser);
  scan_ = &scan;
  detector_.detect(scan, frame_.candidates);
  candidates_odom_.resize(frame_.candidates.size());
  for (size_t c = 0; c < frame_.candidates.size(); ++c)
    candidates_odom_[c] = frame_.T_odom_laser * frame_.candidates[c].position;
  owner_.assign(frame_.candidates.size(), -1);
  candidate_since_.resize(frame_.candidates.size());
  for (size_t c = 0; c < frame_.candidates.size(); ++c)
    candidate_since_[c] = returns_.intervalHeldSince(scan, frame_.T_odom_laser, frame_.candidates[c].first_beam,
                                                     frame_.candidates[c].last_beam);

  for (Track& tr : tracks_) {
    tr.kf.predict(dt, options_.accel_sigma);
    tr.seen = false;
    tr.leg_count = 0;
    tr.leg_candidates = {-1, -1};
  }
  // Confirmed people choose first: a tentative candidate must not steal a known person's leg.
  associate(true, t);
  associate(false, t);

  // Every leg-shaped return that no confirmed person took feeds the clutter map.
  for (size_t c = 0; c < candidates_odom_.size(); ++c) {
    const int o = owner_[c];
    if (o >= 0 && tracks_[size_t(o)].id > 0) continue;
    // Nor near a confirmed person: her legs while she is briefly missed are not clutter.
    bool near_person = false;
    for (const Track& tr : tracks_)
      near_person |= tr.id > 0 && (tr.kf.position() - candidates_odom_[c]).norm() < 0.5;
    // Nor where a lost person may stand waiting: she must not become clutter before she is
    // found again.
    for (const LostPerson& l : lost_)
      near_person |= reidDistance(candidates_odom_[c], l.position, l.velocity, l.last_seen, t) < 1.0;
    if (!near_person) clutter_.observe(candidates_odom_[c], t);
  }
  for (Track& tr : tracks_) {
    if (tr.leg_count == 0) continue;
    Eigen::Vector2d z;
    Eigen::Matrix2d R;
    measurement(tr, z, R);
    tr.kf.update(z, R);
    tr.seen_position = tr.kf.position();
    tr.seen_velocity = tr.kf.velocity();
    tr.seen = true;
    tr.last_seen = t;
    tr.seen_legs = tr.legs;
    tr.seen_leg_count = tr.leg_count;
    ++tr.hits;
    tr.history.push_back({t, z, tr.legs, tr.leg_count});
    if (tr.path.empty() || t - tr.path.back().first >= options_.path_step) tr.path.emplace_back(t, tr.kf.position());
    while (!tr.path.empty() && t - tr.path.front().first > options_.path_memory) tr.path.pop_front();
    while (tr.history.size() > 2 && t - tr.history[1].t >= options_.motion_window)
      tr.history.pop_front();
    if (tr.id == 0) rememberTentative(tr, t, z);
    confirm(tr, t);
  }

  for (size_t c = 0; c < candidates_odom_.size(); ++c) {
    LegCandidate& cand = frame_.candidates[c];
    cand.person = owner_[c] >= 0 && tracks_[size_t(owner_[c])].id > 0;
    cand.clutter = !cand.person && clutter_.isStatic(candidates_odom_[c], t);
  }

  // Births from candidates nobody took, two legs close together making one person.
  for (int c = 0; c < int(candidates_odom_.size()); ++c) {
    if (owner_[size_t(c)] >= 0) continue;
    const Eigen::Vector2d& pc = candidates_odom_[size_t(c)];
    bool near_person = false;
    for (const Track& tr : tracks_)
      if (tr.id > 0 && (tr.kf.position() - pc).norm() < options_.no_birth_near_person)
        near_person = true;
    if (near_person) continue;
    if (clutter_.isStatic(pc, t)) continue;  // static clutter: no person is born there
    Track tr;
    tr.key = next_key_++;
    tr.legs[0] = pc;
    tr.leg_count = frame_.candidates[size_t(c)].both_legs ? 2 : 1;
    tr.legs[1] = pc;
    owner_[size_t(c)] = int(tracks_.size());
    if (tr.leg_count == 1 && !frame_.candidates[size_t(c)].both_legs) {
      int best = -1;
      double best_d = options_.birth_pair_distance;
      for (int o = c + 1; o < int(candidates_odom_.size()); ++o) {
        if (owner_[size_t(o)] >= 0 || frame_.candidates[size_t(o)].both_legs) continue;
        const double d = (candidates_odom_[size_t(o)] - pc).norm();
        if (d < best_d) best_d = d, best = o;
      }
      if (best >= 0) {
        owner_[size_t(best)] = int(tracks_.size());
        tr.legs[1] = candidates_odom_[size_t(best)];
        tr.leg_count = 2;
      }
    }
    const Eigen::Vector2d z = 0.5 * (tr.legs[0] + tr.legs[1]);
    tr.kf =
        KalmanTrack(z, tr.leg_count == 2 ? options_.two_leg_sigma : options_.one_leg_sigma, 1.0);
    tr.born = tr.last_seen = t;
    tr.seen_legs = tr.legs;
    tr.seen_leg_count = tr.leg_count;
    tr.hits = 1;
    tr.seen = true;
    tr.history.push_back({t, z, tr.legs, tr.leg_count});
    rememberTentative(tr, t, z);
    tracks_.push_back(std::move(tr));
  }

  if (std::fmod(t, 5.0) < 0.1) {  // now and then: they are linear sweeps
    clutter_.expire(t);
    returns_.expire(t);
  }
  // Deaths, then duplicates (one person split in two tracks): the older identity survives.
  // Confirmed people unseen for too long are lost, but remembered for re-identification.
  for (Track& tr : tracks_) {
    if (tr.id == 0 || tr.last_seen == -1e300 || t - tr.last_seen <= options_.occlusion_timeout)
      continue;
    // Someone confirmed since she vanished, where she could have been then, is her (her
    // filter overshot a sharp turn and her legs made a new track).
    Track* successor = nullptr;
    for (Track& o : tracks_)
      if (o.id > 0 && o.confirmed_at > tr.last_seen && o.id > tr.id &&
          reidDistance(o.confirmed_position, tr.seen_position, tr.seen_velocity, tr.last_seen,
                       o.confirmed_at) < 1.0 &&
          (!successor || o.confirmed_at < successor->confirmed_at))
        successor = &o;
    if (successor) {
      successor->id = tr.id;
      tr.id = 0;
      continue;
    }
    lost_.push_back({tr.id, tr.seen_position, tr.seen_velocity, tr.last_seen});
  }
  std::erase_if(lost_, [&](const LostPerson& l) {
    return l.id != held_id_ && t - l.last_seen > options_.reid_time;
  });
  std::erase_if(tracks_, [&](const Track& tr) {
    return tr.last_seen == -1e300 ||
           t - tr.last_seen > (tr.id > 0 ? options_.occlusion_timeout : options_.tentative_timeout);
  });
  for (size_t a = 0; a < tracks_.size(); ++a) {
    for (size_t b = 0; b < tracks_.size(); ++b) {
      if (a == b || tracks_[a].id == 0) continue;
      Track& ta = tracks_[a];
      Track& tb = tracks_[b];
      const bool b_younger = tb.id == 0 || tb.id > ta.id;
      if (b_younger && (ta.kf.position() - tb.kf.position()).norm() < options_.duplicate_distance)
        tb.last_seen = -1e300;  // marked for removal below
    }
  }
  std::erase_if(tracks_, [](const Track& tr) { return tr.last_seen == -1e300; });

  scan_ = nullptr;
  // The frame: confirmed people in the odom frame and in this scan's laser frame.
  const geometry::Pose2 T_laser_odom = T_laser_odom_;
  const double c = std::cos(T_laser_odom.theta()), s = std::sin(T_laser_odom.theta());
  const Eigen::Matrix2d R_laser_odom = (Eigen::Matrix2d() << c, -s, s, c).finished();
  frame_.people.clear();
  frame_.legs_laser.clear();
  frame_.newly_confirmed.clear();
  for (Track& tr : tracks_) {
    if (tr.id == 0) continue;
    if (!tr.tentative_path.empty()) {
      PeopleFrame::Backlog backlog{tr.id, {}};
      for (const auto& sample : tr.tentative_path)
        if (sample.t < t) backlog.samples.push_back(sample);  // this scan is in `people`
      tr.tentative_path.clear();
      if (!backlog.samples.empty()) frame_.newly_confirmed.push_back(std::move(backlog));
    }
    TrackedPerson p;
    p.id = tr.id;
    p.position = tr.kf.position();
    p.velocity = tr.kf.velocity();
    p.covariance = tr.kf.positionCovariance();
    p.position_laser = T_laser_odom * p.position;
    p.velocity_laser = R_laser_odom * p.velocity;
    p.seen = tr.seen;
    p.last_seen = tr.last_seen;
    p.leg_count = tr.seen ? tr.leg_count : 0;
    for (int l = 0; l < p.leg_count; ++l) {
      p.legs_laser[size_t(l)] = T_laser_odom * tr.legs[size_t(l)];
      frame_.legs_laser.push_back(p.legs_laser[size_t(l)]);
    }
    frame_.people.push_back(p);
  }
  std::sort(frame_.people.begin(), frame_.people.end(),
            [](const TrackedPerson& a, const TrackedPerson& b) { return a.id < b.id; });
  return frame_;
}

}  // namespace cicerone::people
