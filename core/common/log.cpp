#include "core/common/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace cicerone::log {
namespace {

std::mutex& sinkMutex() {
  static std::mutex m;
  return m;
}
Sink& currentSink() {
  static Sink s;
  return s;
}
std::atomic<int> g_min_level{int(Level::Info)};

const char* levelName(Level l) {
  switch (l) {
    case Level::Debug: return "debug";
    case Level::Info: return "info";
    case Level::Warning: return "warning";
    case Level::Error: return "error";
  }
  return "?";
}

}  // namespace

void setSink(Sink sink) {
  std::lock_guard lock(sinkMutex());
  currentSink() = std::move(sink);
}

void setMinimumLevel(Level level) { g_min_level = int(level); }

void write(Level level, std::string_view message) {
  if (int(level) < g_min_level.load(std::memory_order_relaxed)) return;
  std::lock_guard lock(sinkMutex());
  if (currentSink()) {
    currentSink()(level, message);
  } else {
    std::fprintf(stderr, "cicerone %s: %.*s\n", levelName(level), int(message.size()), message.data());
  }
}

}  // namespace cicerone::log
