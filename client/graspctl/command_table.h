#pragma once
// The one list of graspctl's commands, in the order `graspctl --help` lists
// them: ParseGraspctlArgs adds each one, RunGraspctl runs the one parsed.

#include <ostream>
#include <span>

#include "client/graspctl/args.h"
#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct CommandSpec {
  Command command;
  AddedCommand (*add)(CLI::App& app, GraspctlArgs& args);
  int (*run)(const GraspctlArgs& args, std::ostream& out, std::ostream& err);
};

std::span<const CommandSpec> GraspctlCommands();

}  // namespace graspd::graspctl
