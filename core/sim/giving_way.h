#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace cicerone::sim {

/// A walking person as another walker sees them.
struct WalkerState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double body_radius = 0.2;
};

/// What a visitor does about the people around it.
struct GivingWay {
  enum class Kind { None, Wait, StepAside } kind = Kind::None;
  std::vector<Eigen::Vector2d> via;  ///< StepAside: walk via these points, then on
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  ///< where the person given way to stands
};

/// How visitors give way: nobody walks through anybody. A visitor whose way would bring it
/// closer than a passing distance to someone within the next seconds steps aside of that
/// person's line when they come towards it or stand in its way, and waits when they cross or
/// walk ahead of it. `walkable(a, b, r)` says whether a body of radius r can walk straight from
/// a to b without touching walls or obstacles; a side step keeps a little more than the body.
using Walkable = std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&, double)>;
GivingWay giveWay(const WalkerState& me, double heading, const std::vector<WalkerState>& others,
                  const Walkable& walkable);

/// Whom walking on along `way` (a unit vector) at `speed` for the next `horizon` seconds, while
/// the others keep their velocities, would bring my body within `gap` of as we close in (the
/// first such; null: nobody): someone a side step, planned round one person, did not foresee.
const WalkerState* walksInto(const WalkerState& me, const Eigen::Vector2d& way, double speed,
                             const std::vector<WalkerState>& others, double horizon, double gap);

/// After waiting in vain (two people in a corner, each waiting for the other): a step of
/// `distance` away from `from`, or as near to that as the walls allow (up to 90 degrees off);
/// empty when there is no room at all.
std::vector<Eigen::Vector2d> backOff(const WalkerState& me, const Eigen::Vector2d& from,
                                     double distance, const Walkable& walkable);

}  // namespace cicerone::sim
