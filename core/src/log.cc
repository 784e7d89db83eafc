#include "uavtb/core/log.h"

#include <iostream>

namespace uavtb {
namespace {

const char* LevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "?";
}

LogSink& Sink() {
  static LogSink sink = [](LogLevel level, const std::string& msg) {
    if (level >= LogLevel::kWarning)
      std::cerr << "uavtb: " << LevelName(level) << ": " << msg << "\n";
  };
  return sink;
}

}  // namespace

LogSink SetLogSink(LogSink sink) {
  LogSink old = Sink();
  Sink() = std::move(sink);
  return old;
}

void Log(LogLevel level, const std::string& message) {
  if (Sink()) Sink()(level, message);
}

}  // namespace uavtb
