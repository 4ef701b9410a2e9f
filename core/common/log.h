#pragma once

#include <functional>
#include <sstream>
#include <string>
#include <string_view>

namespace cicerone::log {

enum class Level { Debug = 0, Info = 1, Warning = 2, Error = 3 };

using Sink = std::function<void(Level, std::string_view message)>;

/// Replaces the sink (default: stderr). The app routes messages to Qt's logging; thread-safe.
void setSink(Sink sink);
void setMinimumLevel(Level level);
void write(Level level, std::string_view message);

template <typename... Args>
void debug(const Args&... args) { std::ostringstream s; (s << ... << args); write(Level::Debug, s.str()); }
template <typename... Args>
void info(const Args&... args) { std::ostringstream s; (s << ... << args); write(Level::Info, s.str()); }
template <typename... Args>
void warning(const Args&... args) { std::ostringstream s; (s << ... << args); write(Level::Warning, s.str()); }
template <typename... Args>
void error(const Args&... args) { std::ostringstream s; (s << ... << args); write(Level::Error, s.str()); }

}  // namespace cicerone::log
