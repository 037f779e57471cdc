#pragma once
// grpc.health.v1.Health/Check without generated code: the two messages are a
// string and an enum, so they are encoded by hand and sent through gRPC's
// generic stub. That keeps a second copy of health.proto's descriptors out of
// the process (the server side may link gRPC's own). Internal to graspd_client.

#include <memory>
#include <string>

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>
#include <grpcpp/support/status.h>

#include "client/graspd_client.h"

namespace graspd::client {

grpc::Status CheckHealth(const std::shared_ptr<grpc::Channel>& channel,
                         grpc::ClientContext& context, const std::string& service,
                         ServingStatus* status);

}  // namespace graspd::client
