#include "tests/core/topology/loop_revision_scenario.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <variant>

#include "core/sim/simulator.h"
#include "core/sim/world.h"
#include "core/topology/dump_recorder.h"
#include "core/topology/r_node_planner.h"

namespace cicerone::topology::testing {
namespace {

using geometry::Pose2;

constexpr double kMaxTurnRate = 0.6;  ///< rad/s
constexpr int kLookAroundViews = 8;   ///< every 45°, as at a U-node

double clampTurn(double w) { return std::clamp(w, -kMaxTurnRate, kMaxTurnRate); }

/// Drives the loop's corners with the true pose (the controller is not under test; the
/// estimator only ever sees odometry and scans) and records what the revision needs.
class LoopDriver {
 public:
  LoopDriver(const LoopScenarioOptions& options, std::vector<Eigen::Vector2d> corners)
      : options_(options), corners_(std::move(corners)) {}

  /// One scan: returns the command to apply until the next one, or nullopt when done.
  std::optional<sensors::VelocityCommand> onScan(const sensors::LaserScan& scan,
                                                 const sensors::GroundTruth& truth) {
    scan_ = &scan;
    truth_ = &truth;
    laser_in_base_ = scan.T_base_laser.translation();
    switch (state_) {
      case State::Settle:
        return settle();
      case State::LookAround:
        return lookAround();
      case State::Drive:
        return drive();
      case State::Done:
        return std::nullopt;
    }
    return std::nullopt;
  }

  /// Odometry between scans, for the motion each dump carries.
  void onOdometry(const sensors::Odometry& o) {
    if (last_odometry_) {
      distance_ += (o.pose.translation() - last_odometry_->translation()).norm();
      rotation_ += std::abs(geometry::angleDiff(o.pose.theta(), last_odometry_->theta()));
    }
    last_odometry_ = o.pose;
  }

  LoopScenario finish() {
    if (state_ != State::Done)
      throw std::runtime_error("loop scenario: the robot did not finish the loop");
    placeRNodes();
    scenario_.data.same_place = std::make_pair(0, int(scenario_.data.nodes.size()) - 1);
    return std::move(scenario_);
  }

 private:
  enum class State { Settle, LookAround, Drive, Done };

  std::vector<Eigen::Vector2d> observed(int stride) const {
    auto points = scanPointsInBase(*scan_, stride);
    if (options_.observation_range > 0.0) {
      const Eigen::Vector2d laser = scan_->T_base_laser.translation();
      std::erase_if(points, [&](const Eigen::Vector2d& p) {
        return (p - laser).norm() > options_.observation_range;
      });
    }
    return points;
  }

  sensors::VelocityCommand stop() const { return {scan_->timestamp, 0.0, 0.0}; }

  int recordStep(bool forced) {
    const Pose2& odom = scan_->odometry_pose;
    if (forced) {
      dumps_.dumpNow(scan_->timestamp, odom);
    } else if (!dumps_.offer(scan_->timestamp, odom)) {
      return -1;
    }
    RevisionStep step;
    step.timestamp = scan_->timestamp;
    step.odometry_pose = odom;
    step.distance_travelled = distance_;
    step.rotation_travelled = rotation_;
    step.scan = observed(options_.dump_scan_stride);
    distance_ = rotation_ = 0.0;
    scenario_.data.steps.push_back(std::move(step));
    scenario_.step_truth.push_back(truth_->robot);
    scenario_.path_length = dumps_.dumps().back().path_length;
    return int(scenario_.data.steps.size()) - 1;
  }

  /// Waits for the base to stand still before a U-node's look-around.
  std::optional<sensors::VelocityCommand> settle() {
    if (++settle_scans_ < 3) return stop();
    settle_scans_ = 0;
    const int step = recordStep(true);
    RevisionNode node;
    node.id = int(scenario_.data.nodes.size()) + 1;
    node.type = NodeType::User;
    node.step = step;
    scenario_.data.nodes.push_back(std::move(node));
    u_steps_.push_back(step);
    node_pose_ = scan_->odometry_pose;
    view_ = 0;
    addView();
    state_ = State::LookAround;
    return lookAround();
  }

  void addView() {
    const Pose2 T_node_base = node_pose_.between(scan_->odometry_pose);
    RevisionNode& node = scenario_.data.nodes.back();
    const Eigen::Vector2d laser = (T_node_base * scan_->T_base_laser).translation();
    for (const auto& p : observed(1)) {
      node.local_map.push_back(T_node_base * p);
      node.local_map_origins.push_back(laser);
    }
  }

  /// Turns in place by 45° steps and adds a standing scan at each heading to the node's map.
  std::optional<sensors::VelocityCommand> lookAround() {
    const double target = node_pose_.theta() + geometry::degToRad(45.0) * (view_ + 1);
    const double error = geometry::angleDiff(target, scan_->odometry_pose.theta());
    if (std::abs(error) > 0.01) {
      still_scans_ = 0;
      const double w = clampTurn(1.5 * error);
      return sensors::VelocityCommand{scan_->timestamp, 0.0,
                                      std::copysign(std::max(std::abs(w), 0.08), w)};
    }
    if (++still_scans_ < 3) return stop();  // a standing scan, not one smeared by the turn
    still_scans_ = 0;
    ++view_;
    if (view_ < kLookAroundViews) {
      addView();
      return stop();
    }
    // Back at the node's heading: this dump carries the look-around's wheel motion.
    recordStep(true);
    if (next_corner_ >= corners_.size()) {
      state_ = State::Done;
      return stop();
    }
    state_ = State::Drive;
    return stop();
  }

  std::optional<sensors::VelocityCommand> drive() {
    recordStep(false);
    const Pose2& pose = truth_->robot;
    const Eigen::Vector2d to = corners_[next_corner_] - pose.translation();
    const double distance = to.norm();
    if (distance < 0.06) {
      ++next_corner_;
      state_ = State::Settle;
      return stop();
    }
    const double error = geometry::angleDiff(std::atan2(to.y(), to.x()), pose.theta());
    if (std::abs(error) > 0.25)
      return sensors::VelocityCommand{scan_->timestamp, 0.0, clampTurn(1.5 * error)};
    double v = std::min(options_.speed, 0.6 * distance + 0.03);
    if (personAhead()) v = 0.0;
    return sensors::VelocityCommand{scan_->timestamp, v, clampTurn(1.5 * error)};
  }

  bool personAhead() const {
    for (const auto& p : truth_->people) {
      const Eigen::Vector2d local = truth_->robot.inverse() * p.position;
      if (local.x() > 0.0 && local.norm() < 1.0 && std::abs(local.y()) < 0.6) return true;
    }
    return false;
  }

  void placeRNodes() {
    const auto& dumps = dumps_.dumps();
    std::vector<RevisionNode> nodes;
    for (size_t u = 0; u < u_steps_.size(); ++u) {
      if (u > 0) {
        const std::vector<DumpPoint> path(dumps.begin() + u_steps_[u - 1],
                                          dumps.begin() + u_steps_[u] + 1);
        for (int at : placeRobotNodes(path)) {
          RevisionNode r;
          r.type = NodeType::Robot;
          r.step = u_steps_[u - 1] + at;
          r.local_map = scenario_.data.steps[size_t(r.step)].scan;  // its front scan only
          r.local_map_origins.assign(r.local_map.size(), laser_in_base_);
          nodes.push_back(std::move(r));
        }
      }
      nodes.push_back(std::move(scenario_.data.nodes[u]));
    }
    for (size_t n = 0; n < nodes.size(); ++n) nodes[n].id = int(n) + 1;
    scenario_.data.nodes = std::move(nodes);
  }

  LoopScenarioOptions options_;
  std::vector<Eigen::Vector2d> corners_;
  size_t next_corner_ = 0;
  State state_ = State::Settle;
  const sensors::LaserScan* scan_ = nullptr;
  const sensors::GroundTruth* truth_ = nullptr;
  DumpRecorder dumps_;
  std::optional<Pose2> last_odometry_;
  double distance_ = 0.0, rotation_ = 0.0;
  int settle_scans_ = 0, still_scans_ = 0, view_ = 0;
  Pose2 node_pose_;
  Eigen::Vector2d laser_in_base_ = Eigen::Vector2d::Zero();
  std::vector<int> u_steps_;  ///< steps of the U-nodes, in path order
  LoopScenario scenario_;
};

}  // namespace

LoopScenario runLoopScenario(const LoopScenarioOptions& options) {
  auto world = sim::loadWorld(std::string(CICERONE_SOURCE_DIR) + "/resources/worlds/loop.json");
  if (!world.ok()) throw std::runtime_error(world.error().message);
  sim::SimulatorOptions sim_options;
  sim_options.seed = options.seed;
  sim_options.camera.enabled = false;  // the revision here uses the scans only
  sim_options.visitors = false;
  sim_options.tour = "loop";
  sim::Simulator simulator(std::move(world.value()), sim_options);
  // Counter-clockwise round the block along the corridor's middle, back to the start corner.
  LoopDriver driver(options, {{16.0, 1.0}, {16.0, 9.0}, {1.0, 9.0}, {1.0, 1.0}});
  std::vector<sensors::Message> out;
  while (simulator.time() < 900.0) {
    out.clear();
    simulator.step(out);
    bool done = false;
    for (const auto& m : out) {
      if (const auto* o = std::get_if<sensors::Odometry>(&m)) driver.onOdometry(*o);
      if (const auto* s = std::get_if<sensors::LaserScan>(&m)) {
        const auto truth = simulator.groundTruth();
        const auto command = driver.onScan(*s, truth);
        if (!command) {
          done = true;
          break;
        }
        simulator.setCommand(*command);
      }
    }
    if (done) break;
  }
  return driver.finish();
}

std::vector<geometry::Pose2> nodeTruth(const LoopScenario& scenario) {
  std::vector<geometry::Pose2> truth;
  for (const RevisionNode& n : scenario.data.nodes)
    truth.push_back(scenario.step_truth[size_t(n.step)]);
  return truth;
}

NodeErrors nodeErrors(const std::vector<geometry::Pose2>& estimate,
                      const std::vector<geometry::Pose2>& truth) {
  NodeErrors e;
  const size_t n = std::min(estimate.size(), truth.size());
  if (n < 2) return e;
  for (size_t k = 1; k < n; ++k) {
    const Pose2 est = estimate.front().between(estimate[k]);
    const Pose2 tru = truth.front().between(truth[k]);
    const double dp = est.distanceTo(tru);
    const double dr = std::abs(geometry::angleDiff(est.theta(), tru.theta()));
    e.mean_position += dp / double(n - 1);
    e.mean_rotation += dr / double(n - 1);
    e.max_position = std::max(e.max_position, dp);
    e.max_rotation = std::max(e.max_rotation, dr);
  }
  return e;
}

}  // namespace cicerone::topology::testing
