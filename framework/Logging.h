#pragma once

// Logging through spdlog. Every line names the controller thread and module it came from (taken from the
// ExecutionContext), e.g. "12:00:01.250 warn [action/MotionEngine] ...". The level comes from the
// SPLKIT_LOG_LEVEL environment variable (trace, debug, info, warn, error, off; default info); the tests
// run with it set to warn, so they stay quiet unless something is wrong.

#include <spdlog/spdlog.h>

#include <string>

namespace splkit {

spdlog::logger& log();
void setLogLevel(spdlog::level::level_enum level);
// Parses a level name; false if unknown.
bool parseLogLevel(const std::string& name, spdlog::level::level_enum& level);
// Adds a sink (a log file, a test's capture) with the same line format as the console.
// Not thread-safe against concurrent logging: add sinks before the controller starts.
void addLogSink(const spdlog::sink_ptr& sink);

}  // namespace splkit
