#pragma once

#include <optional>
#include <string>

#include "core/pipeline/engine.h"
#include "core/sensors/ground_truth.h"
#include "core/sim/world.h"

namespace cicerone::app_cli {

/// The scripted curator's words (a tour's waypoint commands), as the laptop would send them:
/// FOLLOW, a node HERE or THERE with its label, QUIT. Shared by the CLI and the window.
/// FOLLOW is pressed afresh (whoever the robot waited for is let go); with `truth` (where she
/// really stands, which she knows) she also clicks herself in the lidar view: the confirmed
/// person within 0.6 m of her, if there is one.
void sayToEngine(const sim::CuratorCommand& command, pipeline::Engine& engine,
                 const sensors::GroundTruth* truth = nullptr);

/// A tour's commands name known node categories; the problem, naming world, tour and waypoint.
std::optional<std::string> checkTourCommands(const sim::World& world, const std::string& tour_name);

}  // namespace cicerone::app_cli
