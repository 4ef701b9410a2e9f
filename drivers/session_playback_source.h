#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/session_store.h"
#include "drivers/paced_source.h"

namespace cicerone::drivers {

/// Replays a session's journal through the DataSource interface, like a log: the same messages
/// in the same order, the curator's commands among them, at any speed. The file is opened read
/// only, so a replay with other settings never changes what was recorded. Records are read in
/// chunks as they are played, so an hour-long session starts at once.
class SessionPlaybackSource : public PacedSource {
 public:
  static Result<std::unique_ptr<SessionPlaybackSource>> open(const std::string& path);

  const io::JournalSummary& summary() const { return summary_; }
  double duration() const { return summary_.last_stamp - summary_.first_stamp; }
  /// Records that could not be decoded so far, each naming the file and record (played on).
  std::vector<std::string> issues() const;

 private:
  class Producer;
  SessionPlaybackSource(std::string name, std::unique_ptr<Producer> producer, Producer* raw);
  io::JournalSummary summary_;
  Producer* producer_ = nullptr;  ///< owned by PacedSource
};

}  // namespace cicerone::drivers
