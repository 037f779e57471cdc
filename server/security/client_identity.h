#pragma once
// Who a call comes from, for per-client limits and metrics: the client name the
// token check put into the call's auth context (token_auth_processor.h), else
// the peer's address without the port. Thread-safe (reads the call's context).

#include <grpcpp/server_context.h>

#include <string>
#include <string_view>

namespace graspd::server {

// Auth-context property holding the name of the client whose token a call
// carried (set by the token check; absent when no tokens file is configured).
inline constexpr char kClientNameProperty[] = "graspd.client_name";
// Set ("true") when the token's entry lists its robots; then one kClientRobotProperty
// value per robot it may use (server/security/robot_access.h).
inline constexpr char kClientRobotsLimitedProperty[] = "graspd.client_robots_limited";
inline constexpr char kClientRobotProperty[] = "graspd.client_robot";

// The token's client name when present, else the peer's address without the
// port: "ipv4:127.0.0.1:5555" -> "127.0.0.1", "ipv6:[::1]:5555" -> "::1",
// "unix:/tmp/s" -> "/tmp/s".
std::string ClientIdentity(const grpc::ServerContextBase& context);

// The address part of a gRPC peer string (see ClientIdentity); "" stays "".
std::string PeerAddressWithoutPort(std::string_view peer);

}  // namespace graspd::server
