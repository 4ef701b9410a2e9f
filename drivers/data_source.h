#pragma once

#include <functional>
#include <string>

#include "core/sensors/message.h"
#include "core/sensors/velocity_command.h"

namespace cicerone::drivers {

/// What a source is doing, for the status bar and the CLI.
struct SourceStatus {
  bool running = false;
  bool paused = false;
  bool finished = false;
  double speed = 1.0;          ///< playback factor; 0 = as fast as possible
  double source_time = 0.0;    ///< timestamp of the last message delivered
  double start_time = 0.0;     ///< timestamp of the first message
  unsigned long long messages = 0;
  unsigned long long errors = 0;  ///< malformed input skipped so far
};

/// The one interface through which the simulator, log playback and real devices deliver data.
/// A source runs its own thread; `sink` is called from that thread, in timestamp order.
class DataSource {
 public:
  using Sink = std::function<void(sensors::Message&&)>;
  virtual ~DataSource() = default;

  virtual std::string name() const = 0;
  virtual void start(Sink sink) = 0;
  virtual void stop() = 0;
  virtual void setPaused(bool paused) = 0;
  /// While paused: deliver everything up to and including the next laser scan.
  virtual void stepOnce() = 0;
  /// Playback speed relative to real time; 0 means as fast as possible.
  virtual void setSpeed(double factor) = 0;
  /// Blocks until the source has delivered everything (logs) or has been stopped.
  virtual void waitUntilFinished() = 0;
  virtual SourceStatus status() const = 0;
  /// The velocity the base should follow. Sources without a base (logs) ignore it.
  virtual void sendCommand(const sensors::VelocityCommand& command) = 0;
};

}  // namespace cicerone::drivers
