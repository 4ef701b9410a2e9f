#include "core/sim/giving_way.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cicerone::sim {
namespace {

constexpr double kHorizon = 2.5;     // s ahead that people look for someone in their way
constexpr double kLookout = 3.5;     // m: farther people are not considered
constexpr double kPassingGap = 0.35;  // m between two bodies passing each other
constexpr double kMoving = 0.15;     // m/s: slower is standing

Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

GivingWay giveWay(const WalkerState& me, double heading, const std::vector<WalkerState>& others,
                  const Walkable& walkable) {
  const Eigen::Vector2d h(std::cos(heading), std::sin(heading));
  // The most imminent conflict: the other whose closest approach comes first.
  const WalkerState* conflict = nullptr;
  double first = std::numeric_limits<double>::infinity();
  for (const WalkerState& q : others) {
    const Eigen::Vector2d d = q.position - me.position;
    if (d.norm() > kLookout) continue;
    const bool ahead = d.dot(h) > 0.0;
    const bool coming = q.velocity.dot(-d) > 0.0;
    if (!ahead && !coming) continue;  // behind and not coming: theirs to avoid
    const Eigen::Vector2d vr = q.velocity - me.velocity;
    const double t = vr.squaredNorm() > 1e-6 ? std::clamp(-d.dot(vr) / vr.squaredNorm(), 0.0, kHorizon)
                                             : 0.0;
    const double miss = (d + t * vr).norm();
    if (miss < me.body_radius + q.body_radius + kPassingGap && t < first) {
      first = t;
      conflict = &q;
    }
  }
  if (!conflict) return {};
  const WalkerState& q = *conflict;
  const Eigen::Vector2d d = q.position - me.position;
  const double q_speed = q.velocity.norm();
  // Coming the other way (within 60 degrees of head-on); a crossing is waited for.
  const bool towards = q_speed > kMoving && q.velocity.dot(h) < -0.5 * q_speed;
  const bool standing_in_the_way = q_speed <= kMoving;
  if (!towards && !standing_in_the_way) return {GivingWay::Kind::Wait, {}, q.position};
  // Step aside of q's line (for someone standing: of my own line through them).
  const Eigen::Vector2d line = towards ? Eigen::Vector2d(q.velocity / q_speed) : h;
  const Eigen::Vector2d n = perp(line);
  const double offset = (me.position - q.position).dot(n);
  const double past = std::max(d.dot(h), 0.0) + 0.8;
  // As wide a berth as the room allows (a corridor leaves less), the near side first.
  const double clear = me.body_radius + 0.12;
  for (const double gap : {kPassingGap, 0.25, 0.15}) {
    const double wanted = me.body_radius + q.body_radius + gap + 0.05;
    for (const double side : {offset >= 0.0 ? 1.0 : -1.0, offset >= 0.0 ? -1.0 : 1.0}) {
      const double shift = wanted - side * offset;  // > 0: how far to move sideways
      if (shift <= 0.0) continue;
      const Eigen::Vector2d a = me.position + side * shift * n + 0.3 * h;
      const Eigen::Vector2d b = me.position + side * shift * n + past * h;
      if (walkable(me.position, a, clear) && walkable(a, b, clear)) {
        return {GivingWay::Kind::StepAside, {a, b}, q.position};
      }
    }
  }
  return {GivingWay::Kind::Wait, {}, q.position};
}

const WalkerState* walksInto(const WalkerState& me, const Eigen::Vector2d& way, double speed,
                             const std::vector<WalkerState>& others, double horizon, double gap) {
  const Eigen::Vector2d mine = speed * way;
  for (const WalkerState& q : others) {
    const Eigen::Vector2d d = q.position - me.position;
    const Eigen::Vector2d vr = q.velocity - mine;
    if (d.dot(vr) >= 0.0) continue;  // not closing in
    const double t = std::min(-d.dot(vr) / vr.squaredNorm(), horizon);
    if ((d + t * vr).norm() < me.body_radius + q.body_radius + gap) return &q;
  }
  return nullptr;
}

std::vector<Eigen::Vector2d> backOff(const WalkerState& me, const Eigen::Vector2d& from,
                                     double distance, const Walkable& walkable) {
  const Eigen::Vector2d away = me.position - from;
  const double base = away.norm() > 1e-6 ? std::atan2(away.y(), away.x()) : 0.0;
  for (const double off : {0.0, 0.785, -0.785, 1.571, -1.571}) {
    const Eigen::Vector2d to =
        me.position + distance * Eigen::Vector2d(std::cos(base + off), std::sin(base + off));
    if (walkable(me.position, to, me.body_radius + 0.12)) return {to};
  }
  return {};
}

}  // namespace cicerone::sim
