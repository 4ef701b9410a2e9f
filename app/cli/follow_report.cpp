#include "app/cli/follow_report.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace cicerone::cli {

FollowReport::FollowReport(const sim::World& world, double robot_radius, double curator_min,
                           double curator_max)
    : scene_(world),
      robot_radius_(robot_radius),
      curator_min_(curator_min),
      curator_max_(curator_max) {}

void FollowReport::add(const sensors::GroundTruth& truth, const people::FollowStatus& status,
                       const people::PeopleFrame* frame, const sensors::LaserScan* scan) {
  const double t = truth.timestamp;
  if (first_time_ < 0) first_time_ = t;
  last_time_ = t;
  ++samples_;
  last_status_ = status;
  const Eigen::Vector2d robot = truth.robot.translation();
  double speed = 0.0;
  if (last_robot_) {
    robot_path_ += (robot - *last_robot_).norm();
    if (t > last_sample_time_) speed = (robot - *last_robot_).norm() / (t - last_sample_time_);
  }
  last_robot_ = robot;
  last_sample_time_ = t;
  if (truth.robot_in_collision && !in_collision_) {
    ++collisions_;
    Collision c{t, robot, speed, -1, 1e9};
    for (const auto& p : truth.people)
      if (const double d = (p.position - robot).norm(); d < c.person_distance) c.person = p.id, c.person_distance = d;
    collision_events_.push_back(c);
  }
  in_collision_ = truth.robot_in_collision;
  // Clearance from the robot's footprint to walls and things (searched up to 2 m).
  min_obstacle_clearance_ = std::min(
      min_obstacle_clearance_, scene_.clearance(robot, robot_radius_ + 2.0, 1.3) - robot_radius_);
  const sensors::GroundTruth::Person* curator = nullptr;
  for (const auto& p : truth.people) {
    if (p.is_curator) curator = &p;
    // People's bodies are about 0.2 m in radius.
    const double clearance = (p.position - robot).norm() - robot_radius_ - 0.2;
    if (clearance < min_people_clearance_) min_people_clearance_ = clearance, min_people_clearance_at_ = t;
  }
  // People among themselves (centres; bodies touch at about 0.4 m): what the tracker faces.
  for (size_t a = 0; a < truth.people.size(); ++a)
    for (size_t b = a + 1; b < truth.people.size(); ++b) {
      const double apart = (truth.people[a].position - truth.people[b].position).norm();
      if (apart < closest_people_apart_) closest_people_apart_ = apart, closest_people_apart_at_ = t;
    }
  if (frame && scan) evaluator_.add(*frame, *scan, truth);
  if (status.target_id != 0 && acquired_time_ < 0) acquired_time_ = t;
  // A change to someone else (FOLLOW switched off, e.g. by QUIT, is no change of target).
  if (status.target_id != 0 && status.target_id != last_target_ && last_target_ != 0) ++target_changes_;
  if (status.target_id != 0) last_target_ = status.target_id;
  if (!curator) return;
  if (last_curator_) curator_path_ += (curator->position - *last_curator_).norm();
  last_curator_ = curator->position;
  if (acquired_time_ < 0) return;
  ++samples_after_acquire_;
  if (status.state == people::FollowState::Following) ++tracked_;
  // Is the target the curator? (a switch to someone else would show here)
  if (frame && scan && status.target_id) {
    if (const auto* p = frame->find(status.target_id)) {
      const Eigen::Vector2d map = (truth.robot * scan->T_base_laser) * p->position_laser;
      if ((map - curator->position).norm() > 0.6) ++wrong_target_;
    }
  }
  const double d = (curator->position - robot).norm();
  distances_.push_back(d);
  distance_sum_ += d;
  distance_min_ = std::min(distance_min_, d);
  distance_max_ = std::max(distance_max_, d);
  if (d >= curator_min_ && d <= curator_max_) ++within_;
}

QJsonObject FollowReport::toJson(double wall_seconds, bool tour_finished) const {
  QJsonObject o;
  const double n = std::max<double>(1.0, double(samples_after_acquire_));
  std::vector<double> sorted = distances_;
  std::sort(sorted.begin(), sorted.end());
  auto pct = [&](double q) {
    return sorted.empty() ? 0.0
                          : sorted[size_t(std::min<double>(sorted.size() - 1, q * sorted.size()))];
  };
  o["simulated_seconds"] = last_time_ - std::max(0.0, first_time_);
  o["wall_seconds"] = wall_seconds;
  o["tour_finished"] = tour_finished;
  o["target_acquired_at"] = acquired_time_;
  o["tracked_fraction"] = double(tracked_) / n;
  QJsonObject dist;
  dist["mean"] = distances_.empty() ? 0.0 : distance_sum_ / double(distances_.size());
  dist["min"] = distances_.empty() ? 0.0 : distance_min_;
  dist["max"] = distance_max_;
  dist["p05"] = pct(0.05);
  dist["p50"] = pct(0.5);
  dist["p95"] = pct(0.95);
  dist["within_band_fraction"] = double(within_) / n;
  dist["band"] = QJsonObject{{"min", curator_min_}, {"max", curator_max_}};
  o["distance_to_curator"] = dist;
  o["min_clearance_obstacles"] = min_obstacle_clearance_;
  o["min_clearance_people"] = min_people_clearance_;
  o["min_clearance_people_at_s"] = min_people_clearance_at_;
  o["closest_people_apart_m"] = closest_people_apart_;
  o["closest_people_apart_at_s"] = closest_people_apart_at_;
  o["collisions"] = collisions_;
  QJsonArray collisions;
  for (const Collision& c : collision_events_)
    collisions.append(QJsonObject{{"t", c.t}, {"robot", QJsonArray{c.robot.x(), c.robot.y()}},
                                  {"robot_speed", c.robot_speed}, {"nearest_person", c.person},
                                  {"nearest_person_distance", c.person_distance}});
  o["collision_events"] = collisions;
  o["losses"] = last_status_.losses;
  o["max_time_to_stop_after_loss"] = last_status_.max_stop_time;
  o["target_changes"] = target_changes_;
  o["target_not_curator_fraction"] = double(wrong_target_) / n;
  o["identity_switches_curator"] = evaluator_.identitySwitchesOf(0);
  QJsonArray curator_switches;
  for (const auto& w : evaluator_.switchList()) {
    if (w.true_id != 0) continue;
    QJsonObject e{{"t", w.timestamp}, {"from_track", w.from_track}, {"to_track", w.to_track},
                  {"x", w.position.x()}, {"y", w.position.y()}};
    if (std::isfinite(w.nearest_other)) e["nearest_person_m"] = w.nearest_other;
    curator_switches.append(e);
  }
  o["curator_switch_events"] = curator_switches;
  o["curator_tracked_distance_m"] = evaluator_.trackedDistanceOf(0);
  o["curator_walked_m"] = curator_path_;
  o["robot_driven_m"] = robot_path_;
  QJsonObject det;
  det["precision"] = evaluator_.precision();
  det["recall"] = evaluator_.recall();
  det["mean_position_error"] = evaluator_.meanPositionError();
  det["identity_switches"] = evaluator_.identitySwitches();
  det["switches_per_100m"] = evaluator_.switchesPer100m();
  // Where the false people were: per track, how many scans and around where (map frame).
  std::map<int, std::tuple<int, Eigen::Vector2d, double, double>> false_tracks;
  for (const auto& f : evaluator_.falsePositiveList()) {
    auto& [n, sum, from, to] =
        false_tracks.try_emplace(f.track_id, 0, Eigen::Vector2d::Zero(), f.timestamp, f.timestamp).first->second;
    ++n;
    sum += f.position;
    to = f.timestamp;
  }
  QJsonArray false_people;
  for (const auto& [id, v] : false_tracks) {
    const auto& [n, sum, from, to] = v;
    false_people.append(QJsonObject{{"track", id}, {"scans", n}, {"x", sum.x() / n}, {"y", sum.y() / n},
                                    {"from_s", from}, {"to_s", to}});
  }
  det["false_people"] = false_people;
  o["detection"] = det;
  o["final_state"] = QString::fromUtf8(people::followStateName(last_status_.state));
  return o;
}

std::string FollowReport::summary() const {
  const double n = std::max<double>(1.0, double(samples_after_acquire_));
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "tracked:          %.1f %% of the time after acquisition\n"
                "curator distance: mean %.2f m, min %.2f, max %.2f; within 1-2.5 m %.1f %%\n"
                "clearance:        obstacles %.2f m, people %.2f m; collisions %d\n"
                "between people:   centres at least %.2f m apart (t %.1f s)\n"
                "losses:           %d, slowest stop %.2f s\n"
                "identity:         curator switches %d over %.1f m; target changes %d\n"
                "detection:        precision %.3f recall %.3f error %.3f m\n",
                100.0 * double(tracked_) / n,
                distances_.empty() ? 0.0 : distance_sum_ / double(distances_.size()),
                distances_.empty() ? 0.0 : distance_min_, distance_max_,
                100.0 * double(within_) / n, min_obstacle_clearance_, min_people_clearance_,
                collisions_, closest_people_apart_, closest_people_apart_at_, last_status_.losses, last_status_.max_stop_time,
                evaluator_.identitySwitchesOf(0), evaluator_.trackedDistanceOf(0), target_changes_,
                evaluator_.precision(), evaluator_.recall(), evaluator_.meanPositionError());
  std::string out = buf;
  for (const auto& w : evaluator_.switchList()) {
    if (w.true_id != 0) continue;
    std::snprintf(buf, sizeof buf, "curator switch:   t %.1f s at (%.2f, %.2f), track %d -> %d, nearest other person %.2f m\n",
                  w.timestamp, w.position.x(), w.position.y(), w.from_track, w.to_track, w.nearest_other);
    out += buf;
  }
  for (const Collision& c : collision_events_) {
    std::snprintf(buf, sizeof buf,
                  "collision:        t %.1f s at (%.2f, %.2f), robot at %.2f m/s, nearest person %d at %.2f m\n",
                  c.t, c.robot.x(), c.robot.y(), c.robot_speed, c.person, c.person_distance);
    out += buf;
  }
  return out;
}

}  // namespace cicerone::cli
