#include "server/logging/structured_logger.h"

#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <nlohmann/json.hpp>

namespace graspd::server {
namespace {

spdlog::level::level_enum ToSpdlog(LogSeverity s) {
  switch (s) {
    case LogSeverity::kDebug:
      return spdlog::level::debug;
    case LogSeverity::kInfo:
      return spdlog::level::info;
    case LogSeverity::kWarn:
      return spdlog::level::warn;
    case LogSeverity::kError:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

// Text values: bare when they have no space, quote or '=', quoted JSON-style otherwise.
std::string TextValue(const LogField& field) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          const bool bare = !v.empty() && v.find_first_of(" \"=\t\n\r\\") == std::string::npos;
          return bare ? v
                      : nlohmann::json(v).dump(-1, ' ', false,
                                               nlohmann::json::error_handler_t::replace);
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else {
          return nlohmann::json(v).dump();
        }
      },
      field.value);
}

}  // namespace

StructuredLogger::StructuredLogger(LogFormat format, const std::string& level, std::ostream* out)
    : format_(format) {
  spdlog::sink_ptr sink;
  if (out != nullptr) {
    sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(*out, /*force_flush=*/true);
  } else {
    sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  }
  logger_ = std::make_shared<spdlog::logger>("graspd", sink);
  // JSON: the message is the rest of the object's members (already escaped).
  logger_->set_pattern(format == LogFormat::kJson
                           ? R"({"ts":"%Y-%m-%dT%H:%M:%S.%f%z","level":"%l",%v})"
                           : "%Y-%m-%dT%H:%M:%S.%e%z %l %v");
  logger_->set_level(spdlog::level::from_str(level));
  logger_->flush_on(spdlog::level::warn);
}

StructuredLogger::~StructuredLogger() { logger_->flush(); }

void StructuredLogger::Log(LogSeverity severity, const std::string& event,
                           const std::vector<LogField>& fields) {
  const spdlog::level::level_enum level = ToSpdlog(severity);
  if (!logger_->should_log(level)) return;
  std::string line;
  if (format_ == LogFormat::kJson) {
    nlohmann::ordered_json object;
    object["event"] = event;
    for (const LogField& f : fields) {
      std::visit([&](const auto& v) { object[f.key] = v; }, f.value);
    }
    line = object.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    line = line.substr(1, line.size() - 2);  // drop the braces; the pattern adds them
  } else {
    line = event;
    for (const LogField& f : fields) line += " " + f.key + "=" + TextValue(f);
  }
  logger_->log(level, "{}", line);
}

void StructuredLogger::Flush() { logger_->flush(); }

}  // namespace graspd::server
