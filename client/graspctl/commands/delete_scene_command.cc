#include "client/graspctl/commands/delete_scene_command.h"

#include <CLI/CLI.hpp>

#include "client/graspctl/commands.h"
#include "client/graspd_client.h"

namespace graspd::graspctl {

AddedCommand AddDeleteSceneCommand(CLI::App& app, GraspctlArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("delete-scene", "remove a scene this client uploaded (upload)");
  cmd->add_option("name", args.delete_scene, "the scene's name")->required();
  return {cmd, nullptr};
}

int RunDeleteScene(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  client::GraspdClient client(ClientOptionsFor(args));
  graspd::v1::DeleteSceneResponse response;
  const grpc::Status status = client.DeleteScene(args.delete_scene, &response);
  if (!status.ok()) return ReportRpcError(status, err);
  out << "deleted " << args.delete_scene << " (" << response.freed_bytes() << " bytes freed)\n";
  return kExitOk;
}

}  // namespace graspd::graspctl
