#pragma once
// Channel credentials from ClientTlsOptions and the bearer token on calls.
//   tls.enabled = false   plaintext
//   tls.enabled           TLS; roots from ca_file, else the system's
//   + cert_file/key_file  a client certificate (mutual TLS)
// The token goes on each call as "authorization: Bearer <token>" (graspd's
// server/security checks it); every ClientContext made in client/ gets it
// through PrepareContext (call_context.h) or AddBearerToken. Thread-safe.

#include <memory>
#include <string>

#include <grpcpp/client_context.h>
#include <grpcpp/security/credentials.h>

#include "client/graspd_client.h"

namespace graspd::client {

struct ChannelCredentialsResult {
  std::shared_ptr<grpc::ChannelCredentials> credentials;  // null on error
  // "<member>: <why>", e.g. "ca_file: cannot read '/etc/ca.pem'"; "" on success.
  std::string error;
};

// Reads the PEM files now; an unreadable or empty file, a key_file open to
// group or others (core/common/secret_file.h), or a cert_file without a
// key_file (or the reverse), is an error naming the member.
ChannelCredentialsResult MakeChannelCredentials(const ClientTlsOptions& tls);

// Why `token` must not be sent to `address` over these settings, or "": a
// token on a plaintext channel to an address that is not loopback or a unix
// socket (core/common/local_address.h) could be read by anyone on the path.
// The message has no subject; callers prefix the flag or key that set the token.
std::string TokenTransportProblem(const std::string& address, const ClientTlsOptions& tls,
                                  const std::string& token);

// Adds "authorization: Bearer <token>"; nothing for an empty token.
void AddBearerToken(grpc::ClientContext& context, const std::string& token);

}  // namespace graspd::client
