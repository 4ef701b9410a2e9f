#pragma once

#include <string>

namespace cicerone {

/// `text` made safe for XML character data and attribute values (either quote): the five
/// special characters as entities, and the control characters that XML 1.0 forbids dropped
/// (a label typed with a stray control key must not make the whole file unreadable).
std::string escapeXml(const std::string& text);

}  // namespace cicerone
