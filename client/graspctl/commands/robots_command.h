#pragma once
// `graspctl robots [--json]`: RobotService.ListRobots, one line per robot and
// per arm (or the response as one JSON line).

#include <ostream>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct RobotsArgs {
  bool json = false;
};

AddedCommand AddRobotsCommand(CLI::App& app, GraspctlArgs& args);
int RunRobots(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
