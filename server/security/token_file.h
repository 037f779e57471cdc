#pragma once
// The per-client token file (auth.tokens_file): which clients may call graspd,
// each with a bearer token and roles.
//
//   tokens:
//     - name: cell-1-bridge          # the client's name (logs, per-client limits)
//       token: "7f3c...at least 16 characters"
//       roles: [bridge]              # planner, operator, bridge (method_access.h)
//       robots: [cell-1]             # optional: the robots it may announce / pick / stop
//
// Errors are INVALID_ARGUMENT naming the entry, e.g.
// "auth.tokens_file: tokens[2].roles: unknown role 'x'". Names and tokens must be
// unique; a token shorter than kMinTokenLength is refused. Tokens never appear
// in an error message. Plain value types; no thread-safety concerns.

#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace graspd::server {

enum class Role { kPlanner, kOperator, kBridge };

// "planner", "operator", "bridge".
const char* RoleName(Role role);

inline constexpr std::size_t kMinTokenLength = 16;

struct ClientToken {
  std::string name;
  std::string token;
  std::vector<Role> roles;  // at least one, no repeats
  // The robots this client may announce (bridge), pick with (operator) and
  // emergency-stop; nullopt (no `robots` key) = every robot. Never empty.
  std::optional<std::vector<std::string>> robots;
};

// Parses the file's YAML text; `source` ("auth.tokens_file") prefixes every error's field.
Result<std::vector<ClientToken>> ParseTokenFile(const std::string& yaml_text,
                                                const std::string& source = "auth.tokens_file");

// Reads and parses `path`; an unreadable file is an error naming `source`.
Result<std::vector<ClientToken>> LoadTokenFile(const std::string& path,
                                               const std::string& source = "auth.tokens_file");

}  // namespace graspd::server
