#include "server/calls/call_log.h"

#include "server/conversion/status_mapping.h"

namespace graspd::server {

CallLog::CallLog(StructuredLogger& logger, std::string method, std::string request_id,
                 std::string peer)
    : logger_(logger),
      method_(std::move(method)),
      request_id_(std::move(request_id)),
      peer_(std::move(peer)),
      start_(std::chrono::steady_clock::now()) {}

double CallLog::ElapsedMs() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

void CallLog::Finish(const grpc::Status& status) {
  std::vector<LogField> fields = {
      {"method", method_},
      {"request_id", request_id_},
      {"code", std::string(StatusCodeName(status.error_code()))},
      {"duration_ms", ElapsedMs()},
      {"peer", peer_},
  };
  if (!status.ok()) fields.push_back({"error", status.error_message()});
  for (LogField& f : extra_) fields.push_back(std::move(f));
  logger_.Log(status.ok() ? LogSeverity::kInfo : LogSeverity::kWarn, "call", fields);
}

}  // namespace graspd::server
