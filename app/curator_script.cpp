#include "app/curator_script.h"

namespace cicerone::app_cli {

namespace {

/// The tracked person standing where she is (the one she would click), 0 if none.
int trackAt(const sensors::GroundTruth& truth, const pipeline::Engine& engine) {
  const sensors::GroundTruth::Person* her = nullptr;
  for (const auto& p : truth.people)
    if (p.is_curator) her = &p;
  const auto frame = engine.latestPeople();
  const auto scan = engine.latestScan();
  if (!her || !frame || !scan) return 0;
  // The frame's laser pose at its scan, from the true robot pose (the lidar view draws people
  // around the robot, and she sees where she stands relative to it).
  const geometry::Pose2 T_map_laser = truth.robot * scan->T_base_laser;
  int best = 0;
  double best_d = 0.6;
  for (const auto& p : frame->people) {
    const double d = (T_map_laser * p.position_laser - her->position).norm();
    if (d < best_d) best = p.id, best_d = d;
  }
  return best;
}

}  // namespace

void sayToEngine(const sim::CuratorCommand& c, pipeline::Engine& engine, const sensors::GroundTruth* truth) {
  using Kind = sim::CuratorCommand::Kind;
  switch (c.kind) {
    case Kind::Follow:  // she presses FOLLOW: a fresh start, whoever the robot waited for
      engine.setFollow(false);
      engine.setFollow(true);
      if (truth)
        if (const int id = trackAt(*truth, engine)) engine.selectFollowTarget(id);
      return;
    case Kind::Quit: engine.quitGuidance(); return;
    case Kind::TurnRobot:  // she holds the drive pad's turn: FOLLOW lets go of the wheels
      if (engine.followStatus().state != people::FollowState::Off) engine.setFollow(false);
      engine.setTeleop(0.0, c.turn_rate);
      return;
    case Kind::NodeHere:
    case Kind::NodeThere: {
      pipeline::GuidanceWorker::Command command;
      command.where = c.kind == Kind::NodeHere ? pipeline::GuidanceWorker::Where::Here
                                               : pipeline::GuidanceWorker::Where::There;
      command.label = c.label;
      command.category = topology::nodeCategoryFromName(c.category).value_or(topology::NodeCategory::Other);
      command.notes = c.notes;
      engine.requestNode(std::move(command));
      return;
    }
  }
}

std::optional<std::string> checkTourCommands(const sim::World& world, const std::string& tour_name) {
  const sim::Walk* tour = world.findTour(tour_name);
  if (!tour) return std::nullopt;
  for (std::size_t i = 0; i < tour->waypoints.size(); ++i)
    for (const auto& c : tour->waypoints[i].commands)
      if (!topology::nodeCategoryFromName(c.category))
        return "world " + world.name + ", tour " + tour->name + ", waypoint " + std::to_string(i + 1) +
               ": unknown node category \"" + c.category + "\"";
  return std::nullopt;
}

}  // namespace cicerone::app_cli
