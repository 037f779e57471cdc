#include "server/security/listen_exposure.h"

#include "core/common/local_address.h"

namespace graspd::server {
namespace {

bool HasTls(const ServerConfig& c) { return !c.tls.cert_file.empty(); }
bool HasTokens(const ServerConfig& c) { return !c.auth.tokens_file.empty(); }

}  // namespace

MaybeError CheckListenExposure(const ServerConfig& c) {
  if (IsLocalAddress(c.listen_address)) return std::nullopt;
  if (HasTokens(c) && !HasTls(c)) {
    return InvalidArgument(
        "auth.tokens_file",
        "bearer tokens would cross the network in plaintext on listen_address '" +
            c.listen_address +
            "': set tls.cert_file and tls.key_file, or listen on a loopback or unix: address");
  }
  if (c.robot.enabled && !(HasTls(c) && HasTokens(c)) && !c.insecure_robot_control) {
    return InvalidArgument(
        "listen_address",
        "robot control on the non-loopback address '" + c.listen_address +
            "' needs tls.cert_file + tls.key_file and auth.tokens_file; or set robot.enabled: "
            "false for planning only, or insecure_robot_control: true (anyone who reaches the "
            "port can move the robots)");
  }
  return std::nullopt;
}

bool RobotControlIsInsecure(const ServerConfig& c) {
  return c.robot.enabled && c.insecure_robot_control && !IsLocalAddress(c.listen_address) &&
         !(HasTls(c) && HasTokens(c));
}

}  // namespace graspd::server
