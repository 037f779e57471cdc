#pragma once
// The one place graspd::ErrorCode becomes a gRPC status code. The status
// message is Error::ToString(): "field: reason". Thread-safe.

#include <grpcpp/support/status.h>

#include "core/common/result.h"
#include "proto/status_code_name.h"

namespace graspd::server {

grpc::StatusCode ToGrpcCode(ErrorCode code);
grpc::Status ToGrpcStatus(const Error& error);

}  // namespace graspd::server
