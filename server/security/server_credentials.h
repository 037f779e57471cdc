#pragma once
// Credentials for graspd's listening port from tls.* and auth.tokens_file:
//   no cert_file            plaintext
//   cert_file + key_file    TLS
//   + client_ca_file        mutual TLS (client certificate required and verified)
//   + tokens_file           every call's bearer token checked (token_authorizer.h)
//                           by the transport before any handler runs; the
//                           client's name goes into the auth context
//                           (client_identity.h kClientNameProperty).
// gRPC 1.51's InsecureServerCredentials() aborts in SetAuthMetadataProcessor, so
// token checks (plaintext or TLS) run as a core-level auth metadata processor
// on core credentials this file makes (see docs/security.md).

#include <memory>

#include <grpcpp/security/server_credentials.h>

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

// INVALID_ARGUMENT naming the key (tls.*, auth.tokens_file) for any file that
// cannot be read or parsed. Call before the server starts; thread-compatible.
Result<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(const TlsServerConfig& tls,
                                                                       const AuthConfig& auth);

}  // namespace graspd::server
