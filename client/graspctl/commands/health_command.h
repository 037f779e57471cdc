#pragma once
// `graspctl health [--deadline-ms MS]`: prints the server's serving status;
// exit 0 when it is SERVING, 1 when it is not or the call fails.

#include <ostream>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

AddedCommand AddHealthCommand(CLI::App& app, GraspctlArgs& args);
int RunHealth(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
