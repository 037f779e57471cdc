#include "server/calls/request_id.h"

#include <cstdint>
#include <cstdio>
#include <random>

namespace graspd::server {
namespace {

bool IsAcceptableId(std::string_view id) {
  if (id.empty() || id.size() > 128) return false;
  for (char c : id) {
    if (c <= ' ' || c > '~') return false;
  }
  return true;
}

}  // namespace

std::string GenerateRequestId() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(rng()));
  return buffer;
}

std::string RequestIdFor(const grpc::ServerContextBase& context) {
  const auto& metadata = context.client_metadata();
  auto it = metadata.find(kRequestIdKey);
  if (it != metadata.end()) {
    std::string_view id(it->second.data(), it->second.size());
    if (IsAcceptableId(id)) return std::string(id);
  }
  return GenerateRequestId();
}

}  // namespace graspd::server
