#pragma once
// `graspctl plan (--cloud FILE | --scene NAME | --example | --depth ...)
//     [planning options] [--json] [--png OUT.png] [--ply OUT.ply]`:
// one PlanGrasps call; prints a summary (or the response as JSON) and draws
// the grasps over the cloud. Scene and planning options: plan_options.h;
// the arguments are GraspctlArgs::plan.

#include <ostream>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

AddedCommand AddPlanCommand(CLI::App& app, GraspctlArgs& args);
int RunPlan(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
