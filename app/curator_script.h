#pragma once

#include <optional>
#include <string>

#include "core/pipeline/engine.h"
#include "core/sim/world.h"

namespace cicerone::app_cli {

/// The scripted curator's words (a tour's waypoint commands), as the laptop would send them:
/// FOLLOW, a node HERE or THERE with its label, QUIT. Shared by the CLI and the window.
void sayToEngine(const sim::CuratorCommand& command, pipeline::Engine& engine);

/// A tour's commands name known node categories; the problem, naming world, tour and waypoint.
std::optional<std::string> checkTourCommands(const sim::World& world, const std::string& tour_name);

}  // namespace cicerone::app_cli
