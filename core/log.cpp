#include "core/log.hpp"

#include <atomic>
#include <cstdarg>
#include <cstdio>

namespace discern::core {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Warning)};
}

void setLogLevel(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel logLevel() { return static_cast<LogLevel>(g_level.load()); }

void logf(LogLevel level, const char* format, ...) {
  if (!logEnabled(level)) return;
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputc('\n', stderr);
}

}  // namespace discern::core
