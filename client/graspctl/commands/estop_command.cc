#include "client/graspctl/commands/estop_command.h"

#include <CLI/CLI.hpp>

#include "client/graspctl/commands.h"
#include "client/robot_client.h"

namespace graspd::graspctl {

AddedCommand AddEstopCommand(CLI::App& app, GraspctlArgs& args) {
  CLI::App* cmd = app.add_subcommand("estop", "emergency-stop every arm of a robot");
  cmd->add_option("--robot", args.estop.robot, "the robot's name")->required();
  cmd->add_option("--reason", args.estop.reason)->capture_default_str();
  return {cmd, nullptr};
}

int RunEstop(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  client::ClientOptions options = ClientOptionsFor(args);
  options.default_deadline = std::chrono::milliseconds(5'000);
  client::RobotClient robots(options);
  graspd::v1::EmergencyStopResponse response;
  const grpc::Status status =
      robots.EmergencyStop(args.estop.robot, args.estop.reason, {}, &response);
  if (!status.ok()) return ReportRpcError(status, err);
  if (!response.delivered()) {
    // The bridge did not acknowledge: the arms may still be moving.
    err << "error: emergency stop NOT delivered to " << args.estop.robot << ": "
        << response.reason() << " (use the cell's hardware emergency stop)\n";
    return kExitRpcError;
  }
  out << "emergency stop delivered to " << args.estop.robot << " (the bridge acknowledged)\n";
  return kExitOk;
}

}  // namespace graspd::graspctl
