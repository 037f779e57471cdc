#pragma once
// Start-up refusals for a listening port that the network can reach
// (docs/security.md, "Who can reach graspd"). A listen_address that is not
// loopback or a unix socket (core/common/local_address.h) must not
//   - check bearer tokens in plaintext: auth.tokens_file without tls.cert_file
//     (the tokens would cross the network readable by anyone on the path);
//   - offer robot control (robot.enabled) without both TLS and tokens, unless
//     insecure_robot_control is set — then RobotControlIsInsecure is true and
//     graspd logs a warning on every start.
// Pure functions of the config; thread-safe.

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

// INVALID_ARGUMENT naming the key to change ("auth.tokens_file", "listen_address").
MaybeError CheckListenExposure(const ServerConfig& config);

// Robot control is on, and a client needs neither TLS nor a token to use it on
// a non-loopback address (allowed only by insecure_robot_control).
bool RobotControlIsInsecure(const ServerConfig& config);

}  // namespace graspd::server
