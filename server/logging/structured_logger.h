#pragma once
// Structured log lines: one event with key/value fields, written as
// `ts level event key=value ...` (text) or one JSON object per line (json).
// Never pass payloads (cloud bytes) as fields. Thread-safe.

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "server/config/server_config.h"

namespace spdlog {
class logger;
}

namespace graspd::server {

enum class LogSeverity { kDebug, kInfo, kWarn, kError };

struct LogField {
  std::string key;
  std::variant<std::string, std::int64_t, double, bool> value;
};

class StructuredLogger {
 public:
  // `level` as in ServerConfig::log_level. Writes to stderr, or to `out` when
  // given (tests); `out` must outlive the logger.
  StructuredLogger(LogFormat format, const std::string& level, std::ostream* out = nullptr);
  ~StructuredLogger();

  void Log(LogSeverity severity, const std::string& event, const std::vector<LogField>& fields);
  void Flush();

 private:
  LogFormat format_;
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace graspd::server
