// Minimal run log: messages go to a sink the runner owns (stderr by default).
#pragma once

#include <functional>
#include <string>

namespace uavtb {

enum class LogLevel { kDebug, kInfo, kWarning, kError };

using LogSink = std::function<void(LogLevel, const std::string&)>;

// Sets the sink; returns the previous one. Not thread-safe by design: the
// scheduler is single-threaded (ARCHITECTURE.md, Clock and rates).
LogSink SetLogSink(LogSink sink);
void Log(LogLevel level, const std::string& message);

}  // namespace uavtb
