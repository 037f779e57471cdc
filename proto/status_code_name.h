#pragma once
// gRPC status codes spelled as gRPC spells them ("OK", "INVALID_ARGUMENT", ...),
// for logs (server) and error output (client). Thread-safe, pure.

#include <grpcpp/support/status.h>

namespace graspd {

const char* StatusCodeName(grpc::StatusCode code);

}  // namespace graspd
