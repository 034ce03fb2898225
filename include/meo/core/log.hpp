// A process-wide log sink: meo reports progress of long work (LLM tries, retries) and warnings
// through it. Default: nothing is printed. The C ABI's meo_set_log_callback installs a sink.
#pragma once

#include <functional>
#include <string>

namespace meo {

enum class LogLevel : int { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

using LogSink = std::function<void(LogLevel, const std::string&)>;

void set_log_sink(LogSink sink);  // an empty sink turns logging off
void log(LogLevel level, const std::string& message);

}  // namespace meo
