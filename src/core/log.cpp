#include "meo/core/log.hpp"

#include <mutex>

namespace meo {
namespace {

std::mutex& sink_mutex() {
  static std::mutex m;
  return m;
}

LogSink& sink() {
  static LogSink s;
  return s;
}

}  // namespace

void set_log_sink(LogSink s) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  sink() = std::move(s);
}

void log(LogLevel level, const std::string& message) {
  LogSink copy;
  {
    std::lock_guard<std::mutex> lock(sink_mutex());
    copy = sink();
  }
  if (copy) copy(level, message);
}

}  // namespace meo
