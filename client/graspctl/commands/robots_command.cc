#include "client/graspctl/commands/robots_command.h"

#include <CLI/CLI.hpp>

#include "client/graspctl/commands.h"
#include "client/graspctl/json_line.h"
#include "client/robot_client.h"

namespace graspd::graspctl {

AddedCommand AddRobotsCommand(CLI::App& app, GraspctlArgs& args) {
  CLI::App* cmd = app.add_subcommand("robots", "list the attached robots");
  cmd->add_flag("--json", args.robots.json, "print the list as JSON");
  return {cmd, nullptr};
}

int RunRobots(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  client::ClientOptions options = ClientOptionsFor(args);
  options.default_deadline = std::chrono::milliseconds(10'000);
  client::RobotClient robots(options);
  v1::ListRobotsResponse response;
  const grpc::Status status = robots.ListRobots(&response);
  if (!status.ok()) return ReportRpcError(status, err);
  if (args.robots.json) {
    out << ToJsonLine(response) << "\n";
    return kExitOk;
  }
  out << response.robots_size() << " robot(s)\n";
  for (const v1::RobotInfo& robot : response.robots()) {
    out << robot.cell().robot_name() << ": " << robot.cell().arms_size() << " arm(s), "
        << (robot.current_job_id().empty() ? "idle" : "job " + robot.current_job_id()) << "\n";
    for (const v1::ArmState& arm : robot.arms()) {
      out << "  " << arm.arm() << ": " << v1::ArmStatus_Name(arm.status()) << ", "
          << arm.robot_mode() << " / " << arm.safety_mode() << "\n";
    }
  }
  return kExitOk;
}

}  // namespace graspd::graspctl
