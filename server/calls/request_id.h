#pragma once
// Request ids for logs, responses and trailing metadata: the caller's
// `x-request-id` when it is 1–128 printable ASCII characters without spaces,
// else a fresh random id. Thread-safe.

#include <string>

#include <grpcpp/server_context.h>

namespace graspd::server {

inline constexpr char kRequestIdKey[] = "x-request-id";

std::string RequestIdFor(const grpc::ServerContextBase& context);
// 16 lowercase hex digits.
std::string GenerateRequestId();

}  // namespace graspd::server
