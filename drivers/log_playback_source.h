#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/carmen_reader.h"
#include "drivers/paced_source.h"

namespace cicerone::drivers {

/// Plays a CARMEN log (plain, .gz or .bz2) back through the DataSource interface: in timestamp
/// order, in real time, faster, as fast as possible, paused or one scan at a time (all from
/// PacedSource). The whole log is read and sorted when it is opened, so that a log with
/// out-of-order lines still plays in order and its problems are known before playback starts.
class LogPlaybackSource : public PacedSource {
 public:
  /// Fails only if the file cannot be opened; malformed lines are skipped and listed in issues().
  static Result<std::unique_ptr<LogPlaybackSource>> open(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<io::LogIssue>& issues() const { return issues_; }
  /// Seconds from the first to the last message (0 for an empty log).
  double duration() const { return duration_; }
  double firstTimestamp() const { return first_timestamp_; }
  std::size_t scanCount() const { return scan_count_; }
  std::size_t odometryCount() const { return odometry_count_; }
  std::size_t messageCount() const { return message_count_; }
  /// Messages that were out of order in the file (delivered sorted all the same).
  std::size_t outOfOrderCount() const { return out_of_order_; }

 private:
  LogPlaybackSource(std::string name, std::unique_ptr<MessageProducer> producer);

  std::string path_;
  std::vector<io::LogIssue> issues_;
  double duration_ = 0.0;
  double first_timestamp_ = 0.0;
  std::size_t scan_count_ = 0;
  std::size_t odometry_count_ = 0;
  std::size_t message_count_ = 0;
  std::size_t out_of_order_ = 0;
};

}  // namespace cicerone::drivers
