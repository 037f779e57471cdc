#include "server/security/robot_access.h"

#include <string>

#include "server/security/client_identity.h"

namespace graspd::server {

grpc::Status CheckRobotAccess(const grpc::ServerContextBase& context, std::string_view robot) {
  const std::shared_ptr<const grpc::AuthContext> auth = context.auth_context();
  if (auth == nullptr || auth->FindPropertyValues(kClientRobotsLimitedProperty).empty()) {
    return grpc::Status::OK;
  }
  for (const grpc::string_ref& allowed : auth->FindPropertyValues(kClientRobotProperty)) {
    if (std::string_view(allowed.data(), allowed.size()) == robot) return grpc::Status::OK;
  }
  return grpc::Status(grpc::StatusCode::PERMISSION_DENIED,
                      "robot: client '" + ClientIdentity(context) + "' may not use robot '" +
                          std::string(robot) +
                          "' (not in the robots of its auth.tokens_file entry)");
}

}  // namespace graspd::server
