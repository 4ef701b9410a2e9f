#include "core/people/offline_tracks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cicerone::people {
namespace {

/// Laser-frame position and velocity from the odom-frame ones.
void placeInLaser(TrackedPerson& p, const geometry::Pose2& T_odom_laser) {
  const geometry::Pose2 T_laser_odom = T_odom_laser.inverse();
  const double c = std::cos(T_laser_odom.theta()), s = std::sin(T_laser_odom.theta());
  p.position_laser = T_laser_odom * p.position;
  p.velocity_laser = {c * p.velocity.x() - s * p.velocity.y(), s * p.velocity.x() + c * p.velocity.y()};
}

}  // namespace

void OfflineTracks::backfill(const PeopleFrame::Backlog& backlog) {
  for (const auto& sample : backlog.samples) {
    auto it = std::find_if(held_.begin() + std::ptrdiff_t(emitted_), held_.end(),
                           [&](const Held& h) { return h.frame.timestamp == sample.t; });
    if (it == held_.end() || it->frame.find(backlog.id)) continue;  // gone by, or known there
    TrackedPerson p;
    p.id = backlog.id;
    p.position = sample.centre;
    p.seen = true;  // this scan saw the legs her track took
    p.last_seen = sample.t;
    placeInLaser(p, it->frame.T_odom_laser);
    auto& people = it->frame.people;
    people.insert(std::upper_bound(people.begin(), people.end(), p,
                                   [](const TrackedPerson& a, const TrackedPerson& b) { return a.id < b.id; }),
                  p);
    it->measured.emplace_back(backlog.id, sample);
    ++backfilled_;
  }
}

void OfflineTracks::smooth(std::size_t index) {
  const double w = options_.smoothing_half_window;
  if (w <= 0.0) return;
  Held& h = held_[index];
  const double t0 = h.frame.timestamp;
  for (TrackedPerson& p : h.frame.people) {
    if (!p.seen) continue;  // coasting: nothing measured here to fit around
    // Weighted least squares of position = a + b·(t - t0) over the window.
    double sw = 0, st = 0, stt = 0;
    Eigen::Vector2d sp = Eigen::Vector2d::Zero(), stp = Eigen::Vector2d::Zero();
    double earliest = 0.0, latest = 0.0;  // s from this scan: measurements on both sides?
    // Frames are in time order: only those within the window, outwards from this one.
    std::size_t first = index, last = index;
    while (first > 0 && t0 - held_[first - 1].frame.timestamp <= w) --first;
    while (last + 1 < held_.size() && held_[last + 1].frame.timestamp - t0 <= w) ++last;
    for (std::size_t j = first; j <= last; ++j) {
      const Held& o = held_[j];
      const double dt = o.frame.timestamp - t0;
      for (const auto& [id, m] : o.measured) {
        if (id != p.id || m.leg_count == 0) continue;
        const double sigma = m.leg_count >= 2 ? options_.two_leg_sigma : options_.one_leg_sigma;
        // Tricube in time (locally weighted regression): the far ends of the window steady the
        // fit at a glimpse's edges without cutting the corners she turns.
        const double a = std::abs(dt) / w, u = 1.0 - a * a * a;
        const double wt = u * u * u / (sigma * sigma);
        sw += wt, st += wt * dt, stt += wt * dt * dt, sp += wt * m.centre, stp += wt * dt * m.centre;
        earliest = std::min(earliest, dt), latest = std::max(latest, dt);
      }
    }
    const double den = sw * stt - st * st;
    if (den <= 1e-12 * sw * sw) continue;
    // At the first or last scans of a glimpse (she comes into view one leg first, or leaves it
    // behind a door frame) the fit is one-sided: kept when it spans enough of a gait cycle for
    // the legs seen later (or before) to outweigh the lone leg.
    if (!(earliest < 0.0 && latest > 0.0) && (options_.one_sided_min_span <= 0.0 || latest - earliest < options_.one_sided_min_span))
      continue;
    const Eigen::Vector2d slope = (sw * stp - st * sp) / den;
    p.position = (sp - slope * st) / sw;
    p.velocity = slope;
    placeInLaser(p, h.frame.T_odom_laser);
  }
}

std::vector<PeopleFrame> OfflineTracks::release(double newest, bool all) {
  std::vector<PeopleFrame> out;
  while (emitted_ < held_.size() && (all || newest - held_[emitted_].frame.timestamp > options_.lag)) {
    smooth(emitted_);
    out.push_back(held_[emitted_].frame);
    ++emitted_;
  }
  // Kept as long as a frame still to come out may fit over them.
  const double keep = all ? std::numeric_limits<double>::infinity() : options_.lag + options_.smoothing_half_window;
  while (emitted_ > 0 && newest - held_.front().frame.timestamp > keep) {
    held_.pop_front();
    --emitted_;
  }
  return out;
}

std::vector<PeopleFrame> OfflineTracks::push(const PeopleFrame& frame) {
  Held h{frame, {}};
  for (const TrackedPerson& p : frame.people) {
    if (!p.seen || p.leg_count == 0) continue;
    Eigen::Vector2d centre = p.legs_laser[0];
    if (p.leg_count >= 2) centre = 0.5 * (p.legs_laser[0] + p.legs_laser[1]);
    h.measured.emplace_back(p.id, PeopleFrame::Measurement{frame.timestamp, frame.T_odom_laser * centre, p.leg_count});
  }
  held_.push_back(std::move(h));
  for (const auto& backlog : frame.newly_confirmed) backfill(backlog);
  return release(frame.timestamp, false);
}

std::vector<PeopleFrame> OfflineTracks::finish() {
  auto out = release(held_.empty() ? 0.0 : held_.back().frame.timestamp, true);
  held_.clear();
  emitted_ = 0;
  return out;
}

}  // namespace cicerone::people
