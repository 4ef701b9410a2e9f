#pragma once

#include <vector>

#include "core/sensors/message.h"
#include "core/sensors/velocity_command.h"

namespace cicerone::drivers {

/// Produces messages in timestamp order, as fast as asked; PacedSource turns it into a source
/// that keeps real time. Called from one thread only.
class MessageProducer {
 public:
  virtual ~MessageProducer() = default;
  /// Appends the next message(s); returns false when there is nothing more.
  virtual bool produce(std::vector<sensors::Message>& out) = 0;
  virtual void applyCommand(const sensors::VelocityCommand& /*command*/) {}
  /// Malformed input skipped so far.
  virtual unsigned long long errorCount() const { return 0; }
};

}  // namespace cicerone::drivers
