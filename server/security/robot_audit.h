#pragma once
// The audit trail of robot control: one log line (event "robot_audit") per
// Attach (a bridge announcing a robot), Pick and EmergencyStop decision, with
// who (the token's client name, else the peer address), which robot, which job
// and the outcome. Never logs a token or a payload. Thread-safe (the logger is).

#include <grpcpp/server_context.h>

#include <string_view>

#include "server/logging/structured_logger.h"

namespace graspd::server {

// `action`: "attach", "pick", "emergency_stop"; `job`: "" when none; `outcome`:
// OK or the status the call ends with (its code and message are logged).
void AuditRobotCall(StructuredLogger& logger, const grpc::ServerContextBase& context,
                    std::string_view action, std::string_view robot, std::string_view job,
                    const grpc::Status& outcome);

}  // namespace graspd::server
