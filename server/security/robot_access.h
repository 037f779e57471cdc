#pragma once
// Which robots a call's client may use: the `robots` list of its tokens-file
// entry (token_file.h), carried in the call's auth context by the token check.
// No tokens file, or an entry without `robots`, = every robot. Called by the
// RobotService handlers with the robot a call names: the robot a bridge
// announces (Attach), picks with (Pick) and emergency stops (EmergencyStop).
// A limited entry may stop only its own robots: a stop from a stranger's token
// halts another cell's production, and anyone near a robot has its physical
// stop (docs/security.md). Thread-safe (reads the call's context).

#include <grpcpp/server_context.h>

#include <string_view>

namespace graspd::server {

// OK, or PERMISSION_DENIED "robot: client 'x' may not use robot 'y' (...)".
grpc::Status CheckRobotAccess(const grpc::ServerContextBase& context, std::string_view robot);

}  // namespace graspd::server
