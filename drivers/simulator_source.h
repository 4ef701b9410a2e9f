#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sim/simulator.h"
#include "drivers/paced_source.h"

namespace cicerone::drivers {

/// The built-in simulator as a data source: steps the virtual museum in its own thread, in
/// real time (or faster, or as fast as possible), and drives its robot with the commands.
class SimulatorSource : public PacedSource {
 public:
  /// `duration` in simulated seconds; 0 runs until stopped.
  SimulatorSource(sim::World world, sim::SimulatorOptions options, double duration = 0.0);

  /// The world as loaded (immutable; safe to read from any thread).
  const sim::World& world() const { return world_; }
  const sim::SimulatorOptions& options() const { return options_; }

  /// What the scripted curator said since the last call (her tour's commands), from any thread;
  /// `truth`, if given, gets the simulator's ground truth as she said the last of them.
  std::vector<sim::CuratorCommand> takeCuratorCommands(sensors::GroundTruth* truth = nullptr);

  /// Where the simulator thread leaves what she says.
  struct CuratorVoice {
    std::mutex mutex;
    std::vector<sim::CuratorCommand> said;
    sensors::GroundTruth truth;  ///< as she said the last of them
  };

 private:
  SimulatorSource(sim::World world, sim::SimulatorOptions options, double duration,
                  std::shared_ptr<CuratorVoice> voice);

  const sim::World world_;
  const sim::SimulatorOptions options_;
  std::shared_ptr<CuratorVoice> voice_;
};

/// Names of the worlds built into the program ("museum", "corridor").
std::vector<std::string> builtinWorldNames();

/// A world by built-in name, or from a world file path. Errors name what was asked for.
Result<sim::World> loadWorldByName(const std::string& name_or_path);

}  // namespace cicerone::drivers
