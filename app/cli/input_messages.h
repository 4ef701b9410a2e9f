#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/sensors/message.h"

namespace cicerone::cli {

/// The messages of a recorded input, a CARMEN log or a session's journal, for the offline
/// commands (slam, floorplan): the same messages either way.
struct InputMessages {
  std::vector<sensors::Message> messages;
  std::vector<std::string> issues;  ///< malformed lines or records, each naming file and place
};

Result<InputMessages> readLogMessages(const std::string& path);
Result<InputMessages> readSessionMessages(const std::string& path);

}  // namespace cicerone::cli
