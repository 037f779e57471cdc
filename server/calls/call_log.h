#pragma once
// One log line per finished call: method, request id, status code, duration
// and a few caller-chosen scalars (never payloads). Not thread-safe: one
// CallLog belongs to one call.

#include <chrono>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

#include "server/logging/structured_logger.h"

namespace graspd::server {

class CallLog {
 public:
  CallLog(StructuredLogger& logger, std::string method, std::string request_id, std::string peer);

  void Add(LogField field) { extra_.push_back(std::move(field)); }
  // Milliseconds since construction.
  double ElapsedMs() const;
  // Writes the line (info for OK, warn otherwise).
  void Finish(const grpc::Status& status);
  const std::string& request_id() const { return request_id_; }

 private:
  StructuredLogger& logger_;
  std::string method_;
  std::string request_id_;
  std::string peer_;
  std::chrono::steady_clock::time_point start_;
  std::vector<LogField> extra_;
};

}  // namespace graspd::server
