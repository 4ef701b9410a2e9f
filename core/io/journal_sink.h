#pragma once

#include <memory>

#include "core/sensors/message.h"

namespace cicerone::io {

/// Where the engine hands every accepted message, as it arrives (the session journal).
/// record() is called from the source's and the GUI's threads and must never block for long.
class JournalSink {
 public:
  virtual ~JournalSink() = default;
  virtual void record(std::shared_ptr<const sensors::Message> message) = 0;
};

}  // namespace cicerone::io
