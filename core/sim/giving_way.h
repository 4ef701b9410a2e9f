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
};

/// How visitors give way: nobody walks through anybody. A visitor whose way would bring it
/// closer than a passing distance to someone within the next seconds steps aside of that
/// person's line when they come towards it or stand in its way, and waits when they cross or
/// walk ahead of it. `room(p)` is the free distance from p to walls and obstacles; a side
/// step needs room for the body and a little more.
GivingWay giveWay(const WalkerState& me, double heading, const std::vector<WalkerState>& others,
                  const std::function<double(const Eigen::Vector2d&)>& room);

}  // namespace cicerone::sim
