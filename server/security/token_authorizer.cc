#include "server/security/token_authorizer.h"

#include <algorithm>

#include "server/security/method_access.h"

namespace graspd::server {
namespace {

constexpr std::string_view kBearerPrefix = "Bearer ";

}  // namespace

bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  // Every byte of the longer string is visited; no early exit on a mismatch.
  const std::size_t n = std::max(a.size(), b.size());
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

TokenAuthorizer::TokenAuthorizer(std::vector<ClientToken> clients) : clients_(std::move(clients)) {}

const ClientToken* TokenAuthorizer::Find(std::string_view token) const {
  // Compare against every entry, so the time does not say which one matched.
  const ClientToken* found = nullptr;
  for (const ClientToken& client : clients_) {
    if (ConstantTimeEquals(client.token, token)) found = &client;
  }
  return found;
}

AuthDecision TokenAuthorizer::Check(std::string_view method_path,
                                    std::optional<std::string_view> authorization) const {
  const MethodAccess access = AccessFor(method_path);
  const ClientToken* client = nullptr;
  bool well_formed = false;
  if (authorization.has_value() &&
      authorization->substr(0, kBearerPrefix.size()) == kBearerPrefix) {
    well_formed = true;
    client = Find(authorization->substr(kBearerPrefix.size()));
  }
  AuthDecision decision;
  if (client != nullptr) {
    decision.client_name = client->name;
    decision.robots = client->robots;
  }
  if (access == MethodAccess::kPublic) {
    decision.verdict = AuthVerdict::kAllowed;
    return decision;
  }
  if (client == nullptr) {
    decision.verdict = AuthVerdict::kUnauthenticated;
    decision.message = !authorization.has_value() ? "missing authorization: Bearer <token>"
                       : !well_formed             ? "authorization must be 'Bearer <token>'"
                                                  : "unknown token";
    return decision;
  }
  if (access == MethodAccess::kAnyToken || AnyRoleAllows(client->roles, method_path)) {
    decision.verdict = AuthVerdict::kAllowed;
    return decision;
  }
  decision.verdict = AuthVerdict::kPermissionDenied;
  decision.message = "client '" + client->name + "' may not call " + std::string(method_path);
  return decision;
}

}  // namespace graspd::server
