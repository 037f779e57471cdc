#pragma once
// How graspd-bridge reaches graspd: channel credentials from the cell file's
// graspd_tls (plaintext when absent) and the bearer token from
// graspd_token_file, sent on Attach as "authorization: Bearer <token>" (graspd
// lets only role-bridge tokens attach). Read once at start-up. Plain value type.

#include <memory>
#include <string>

#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "core/common/result.h"
#include "robot_bridge/bridge/cell/cell_config.h"

namespace graspd::bridge {

struct GraspdLink {
  std::shared_ptr<grpc::ChannelCredentials> credentials;  // null = plaintext
  std::string server_name;                                // TLS name override; "" = the host
  std::string token;                                      // "" = none
};

// INVALID_ARGUMENT naming the key ("graspd_tls.ca_file", "graspd_token_file")
// for a file that cannot be read, is not PEM, or (the token) is empty; for a
// key or token file open to group or others (core/common/secret_file.h); and
// for a token without graspd_tls to a graspd_address that is not loopback or
// a unix socket (the token would cross the network in plaintext).
Result<GraspdLink> LoadGraspdLink(const CellConfig& cell);

// Channel arguments for the link (the TLS name override).
grpc::ChannelArguments LinkChannelArguments(const GraspdLink& link);

}  // namespace graspd::bridge
