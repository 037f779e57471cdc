#pragma once
// `graspctl estop --robot NAME [--reason TEXT]`: RobotService.EmergencyStop on
// every arm of the robot.

#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct EstopArgs {
  std::string robot;
  std::string reason = "graspctl estop";
};

AddedCommand AddEstopCommand(CLI::App& app, GraspctlArgs& args);
int RunEstop(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
