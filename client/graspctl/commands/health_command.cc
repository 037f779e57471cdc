#include "client/graspctl/commands/health_command.h"

#include <CLI/CLI.hpp>

#include "client/graspctl/commands.h"
#include "client/graspd_client.h"

namespace graspd::graspctl {

AddedCommand AddHealthCommand(CLI::App& app, GraspctlArgs& args) {
  CLI::App* cmd = app.add_subcommand("health", "prints SERVING and exits 0 when the server is");
  cmd->add_option("--deadline-ms", args.health_deadline_ms)->capture_default_str();
  return {cmd, nullptr};
}

int RunHealth(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  client::GraspdClient client(ClientOptionsFor(args));
  client::ServingStatus serving = client::ServingStatus::kUnknown;
  client::CallOptions call;
  call.deadline = std::chrono::milliseconds(args.health_deadline_ms);
  const grpc::Status status = client.Health(&serving, call);
  if (!status.ok()) return ReportRpcError(status, err);
  out << client::ServingStatusName(serving) << "\n";
  return serving == client::ServingStatus::kServing ? kExitOk : kExitRpcError;
}

}  // namespace graspd::graspctl
