#pragma once
// Running graspctl's commands (each in client/graspctl/commands/). Every
// command writes its result to `out` and errors, as
// "error: <GRPC_CODE_NAME>: <message>", to `err`, and returns the exit code:
// 0 success, 1 an RPC failed (or the server is not SERVING), 2 bad local input.

#include <ostream>

#include "client/graspctl/args.h"
#include "client/graspd_client.h"
#include "core/common/result.h"

namespace graspd::graspctl {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRpcError = 1;
inline constexpr int kExitUsage = 2;

// Runs args.command (command_table.cc).
int RunGraspctl(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

// The client options every command connects with (--server and its security options).
client::ClientOptions ClientOptionsFor(const GraspctlArgs& args);

// "error: INVALID_ARGUMENT: field: message" for a local error; kExitUsage.
int ReportLocalError(const Error& error, std::ostream& err);

// "error: <CODE>: <message>" for a failed call; kExitRpcError.
int ReportRpcError(const grpc::Status& status, std::ostream& err);

}  // namespace graspd::graspctl
