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
};

/// Reads a whole log and sorts it by timestamp. Fails only if the file cannot be opened.
Result<CarmenLog> readCarmenLog(const std::string& path);

}  // namespace cicerone::io
