#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/sensors/message.h"

namespace cicerone::io {

/// One line of a log that could not be used, with the place it came from.
struct LogIssue {
  std::string file;
  std::size_t line = 0;  ///< 1-based line number
  std::string message;   ///< what is wrong, e.g. "FLASER: expected 191 fields, found 57"
  /// "file:line: message", the form every error of a log takes.
  std::string toString() const;
};

/// Parses one CARMEN log line. Returns the message, no message (for comments, blank lines,
/// PARAM, SYNC and message types we do not use), or an Error whose text says what is wrong
/// (without file and line: the caller adds those). PARAM lines are stored into `params`.
/// Supported: FLASER and RLASER (n beams over 180 deg from -90 deg: step 180/n deg for even n
/// such as 180 (the last beam at +89 deg), 180/(n-1) for odd n such as 181 or 361 (last at +90),
/// ROBOTLASER1 (its own start angle, fov, resolution, max range, laser and robot pose),
/// ODOM. Timestamps are the ipc_timestamp field, as written.
Result<std::optional<sensors::Message>> parseCarmenLine(std::string_view line,
                                                        std::map<std::string, std::string>& params);

/// Streams a CARMEN log (plain, .gz or .bz2) line by line, in file order. Malformed lines are
/// skipped and recorded as issues; reading goes on.
class CarmenReader {
 public:
  static Result<std::unique_ptr<CarmenReader>> open(const std::string& path);
  virtual ~CarmenReader() = default;

  /// The next usable message; false at the end of the file (or on a read error, see issues()).
  virtual bool next(sensors::Message& out) = 0;
  virtual const std::vector<LogIssue>& issues() const = 0;
  virtual const std::map<std::string, std::string>& params() const = 0;
  virtual std::size_t linesRead() const = 0;
};

/// A whole log in memory, in timestamp order (stable: equal times keep file order).
struct CarmenLog {
  std::string path;
  std::vector<sensors::Message> messages;
  std::map<std::string, std::string> params;
  std::vector<LogIssue> issues;
  std::size_t lines = 0;
  std::size_t out_of_order = 0;  ///< messages whose timestamp was earlier than the one before
  /// Per laser ("front", "rear"): a max-range value found in the data and applied as range_max
  /// to that laser's FLASER/RLASER scans, because the log has no max-range PARAM and its lasers
  /// report a miss as one fixed reading below the 80 m default (ACES: 50.00 m). See
  /// readCarmenLog.
  std::map<std::string, float> detected_max_range;
};

/// Reads a whole log and sorts it by timestamp. Fails only if the file cannot be opened.
/// FLASER/RLASER scans without a max-range PARAM get range_max = 80 m (Intel's 81.83 m misses
/// fall above it). If, for one laser, the largest reading below that occurs at least
/// kMinSentinelCount times and in at least 1 in 1000 valid readings, it is taken to be the
/// laser's "no return" value and becomes that laser's range_max (exclusive, so it is invalid).
Result<CarmenLog> readCarmenLog(const std::string& path);

/// How often the largest reading must repeat before readCarmenLog takes it for a max-range value.
inline constexpr std::size_t kMinSentinelCount = 10;
/// The FLASER/RLASER range_max when the log's PARAM lines give none.
inline constexpr float kDefaultLaserMaxRange = 80.0f;
/// The range_min of every scan: CARMEN writes 0.00 for a failed beam.
inline constexpr float kLaserRangeMin = 0.01f;

}  // namespace cicerone::io
