#pragma once
// graspctl's global connection flags: TLS and the bearer token.
//   --tls                  TLS with the system's roots
//   --tls-ca FILE          roots that sign graspd's certificate (implies TLS)
//   --tls-cert/--tls-key   a client certificate for mutual TLS (implies TLS)
//   --tls-server-name NAME the name checked against the certificate (implies TLS)
//   --token-file FILE      the token, read from a file so it stays out of `ps`;
//                          without it, the environment's GRASPD_TOKEN
// Plain value types; no thread-safety concerns.

#include <string>

#include "client/graspd_client.h"

namespace CLI {
class App;
}  // namespace CLI

namespace graspd::graspctl {

struct ConnectionArgs {
  client::ClientTlsOptions tls;
  std::string token_file;
  std::string token;  // resolved by FinishConnectionArgs (never printed)
};

void AddConnectionFlags(CLI::App& app, ConnectionArgs& args);

// After parsing: any --tls-* turns TLS on; reads the token file (else
// GRASPD_TOKEN); checks the TLS files can be read and the key and token files
// are not open to other users; refuses a token without TLS to a `server` that is
// not loopback or a unix socket. "" or a usage error naming the flag.
std::string FinishConnectionArgs(ConnectionArgs& args, const std::string& server);

// Copies TLS settings and the token into `options`.
void ApplyConnection(const ConnectionArgs& args, client::ClientOptions& options);

}  // namespace graspd::graspctl
