#pragma once
// `graspctl delete-scene NAME`: GraspPlanningService.DeleteScene on a scene
// this client uploaded (`upload`); prints the bytes it freed.

#include <ostream>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

AddedCommand AddDeleteSceneCommand(CLI::App& app, GraspctlArgs& args);
int RunDeleteScene(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
