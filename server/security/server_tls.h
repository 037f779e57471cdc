#pragma once
// The PEM files of tls.* (server/config/server_config.h), read and parsed at start-up
// so that a bad file fails Start() with the key that names it instead of
// failing every handshake later. Plain value types; no thread-safety concerns.

#include <string>

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

struct ServerTlsMaterial {
  std::string cert_chain;   // PEM, tls.cert_file
  std::string private_key;  // PEM, tls.key_file (never logged)
  std::string client_ca;    // PEM, tls.client_ca_file; "" = no client certificates asked for
};

// INVALID_ARGUMENT naming the key ("tls.key_file") for a missing companion
// setting, an unreadable file, a file without a PEM certificate / private key,
// or a key that does not belong to the certificate. Precondition: cert_file set.
Result<ServerTlsMaterial> LoadServerTls(const TlsServerConfig& config);

}  // namespace graspd::server
