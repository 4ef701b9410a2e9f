#include "app/curator_script.h"

namespace cicerone::app_cli {

void sayToEngine(const sim::CuratorCommand& c, pipeline::Engine& engine) {
  using Kind = sim::CuratorCommand::Kind;
  switch (c.kind) {
    case Kind::Follow: engine.setFollow(true); return;
    case Kind::Quit: engine.quitGuidance(); return;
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
