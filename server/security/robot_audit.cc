#include "server/security/robot_audit.h"

#include <string>
#include <vector>

#include "proto/status_code_name.h"
#include "server/security/client_identity.h"

namespace graspd::server {

void AuditRobotCall(StructuredLogger& logger, const grpc::ServerContextBase& context,
                    std::string_view action, std::string_view robot, std::string_view job,
                    const grpc::Status& outcome) {
  std::vector<LogField> fields = {{"action", std::string(action)},
                                  {"client", ClientIdentity(context)},
                                  {"peer", context.peer()},
                                  {"robot", std::string(robot)}};
  if (!job.empty()) fields.push_back({"job", std::string(job)});
  fields.push_back({"outcome", std::string(StatusCodeName(outcome.error_code()))});
  if (!outcome.ok()) fields.push_back({"error", outcome.error_message()});
  // Warn for refusals: a stop that did not reach a robot or a denied attach matters.
  logger.Log(outcome.ok() ? LogSeverity::kInfo : LogSeverity::kWarn, "robot_audit", fields);
}

}  // namespace graspd::server
