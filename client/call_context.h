#pragma once
// Fills a grpc::ClientContext with a call's deadline and x-request-id.
// Internal to graspd_client.

#include <chrono>

#include <grpcpp/client_context.h>

#include "client/graspd_client.h"

namespace graspd::client {

inline void PrepareContext(grpc::ClientContext& context, const CallOptions& call,
                           std::chrono::milliseconds default_deadline) {
  const std::chrono::milliseconds deadline =
      call.deadline.count() > 0 ? call.deadline : default_deadline;
  context.set_deadline(std::chrono::system_clock::now() + deadline);
  if (!call.request_id.empty()) context.AddMetadata("x-request-id", call.request_id);
}

}  // namespace graspd::client
