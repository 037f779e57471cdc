#pragma once
// The token check behind every call when auth.tokens_file is set: reads the
// "authorization: Bearer <token>" value and the method path, finds the client
// (constant-time compare against every token, so timing does not reveal how
// much of a guess matched) and applies method_access.h. gRPC-free so that the
// decision is testable on its own; server_credentials.h runs it as the
// transport's auth metadata processor, before any handler sees the call.
// Immutable after construction; thread-safe.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/security/token_file.h"

namespace graspd::server {

enum class AuthVerdict {
  kAllowed,
  kUnauthenticated,   // no token, a malformed header or an unknown token
  kPermissionDenied,  // a valid token whose roles do not allow the method
};

struct AuthDecision {
  AuthVerdict verdict = AuthVerdict::kUnauthenticated;
  std::string message;      // for the caller; never contains the token
  std::string client_name;  // the token's client when it was valid, else ""
  // The valid token's robots (token_file.h ClientToken::robots); nullopt = every robot.
  std::optional<std::vector<std::string>> robots;
};

class TokenAuthorizer {
 public:
  explicit TokenAuthorizer(std::vector<ClientToken> clients);

  // `authorization`: the header's value, nullopt when the call has none.
  AuthDecision Check(std::string_view method_path,
                     std::optional<std::string_view> authorization) const;

  std::size_t client_count() const { return clients_.size(); }

 private:
  const ClientToken* Find(std::string_view token) const;

  std::vector<ClientToken> clients_;
};

// Equal contents, in time that depends on the lengths only.
bool ConstantTimeEquals(std::string_view a, std::string_view b);

}  // namespace graspd::server
