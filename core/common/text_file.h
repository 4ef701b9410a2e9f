#pragma once

#include <string>

#include "core/common/result.h"

namespace cicerone {

/// Writes `contents` to `path` as they are (binary mode: no newline translation), replacing the
/// file; the error names the path.
Status writeTextFile(const std::string& path, const std::string& contents);
/// The whole file; the error names the path.
Result<std::string> readTextFile(const std::string& path);

}  // namespace cicerone
