#pragma once
/// \file log.hpp
/// A tiny leveled logger writing to stderr; the CLI sets the level.
///
/// \code
///   discern::core::setLogLevel(discern::core::LogLevel::Info);
///   discern::core::logf(discern::core::LogLevel::Info, "iter %d obj %.6e", it, obj);
/// \endcode
namespace discern::core {

enum class LogLevel { Quiet = 0, Error = 1, Warning = 2, Info = 3, Debug = 4 };

void setLogLevel(LogLevel level);
LogLevel logLevel();
inline bool logEnabled(LogLevel level) { return static_cast<int>(level) <= static_cast<int>(logLevel()); }

/// printf-style message at the given level, followed by a newline.
void logf(LogLevel level, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace discern::core
