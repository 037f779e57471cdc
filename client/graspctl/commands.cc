#include "client/graspctl/commands.h"

#include "client/graspctl/command_table.h"

namespace graspd::graspctl {

int RunGraspctl(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  for (const CommandSpec& spec : GraspctlCommands()) {
    if (spec.command == args.command) return spec.run(args, out, err);
  }
  return kExitUsage;
}

client::ClientOptions ClientOptionsFor(const GraspctlArgs& args) {
  client::ClientOptions options;
  options.address = args.server;
  ApplyConnection(args.connection, options);
  return options;
}

int ReportLocalError(const Error& error, std::ostream& err) {
  err << "error: " << ErrorCodeName(error.code) << ": " << error.ToString() << "\n";
  return kExitUsage;
}

int ReportRpcError(const grpc::Status& status, std::ostream& err) {
  err << "error: " << client::FormatStatus(status) << "\n";
  return kExitRpcError;
}

}  // namespace graspd::graspctl
