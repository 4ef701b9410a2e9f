#pragma once

#include <string>

#include "core/common/result.h"
#include "core/export/session_results.h"

namespace cicerone::cli {

/// The session's results as the curator left them: the cache (rebuilt from the journal when it
/// is missing, older than the journal and `rebuild` is set, or garbled) with her edits on top.
/// The file is only read; `command` prefixes what is printed.
Result<exporting::SessionResults> sessionResults(const std::string& path, bool rebuild, const char* command);

}  // namespace cicerone::cli
