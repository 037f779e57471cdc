#pragma once
// `graspctl pick --robot NAME (scene and planning options as for plan)
//     [--target CLASS] [--place x,y,z[,qx,qy,qz,qw]] [--scene-pose x,y,z,qx,qy,qz,qw]
//     [--speed S] [--lift-m M]`:
// RobotService.Pick, printing each progress stage; exit 1 when the pick fails.
// --example's scene pose defaults to the synthetic camera's pose in the table
// frame, i.e. the cell frame is the table frame. The call's deadline is the
// larger of PickArgs::deadline_ms and --deadline-ms. The scene and target are
// GraspctlArgs::pick_plan. (RunPick prints JSON lines when pick_plan.json is
// set, but pick has no --json flag: `pick --json` is a usage error.)

#include <array>
#include <optional>
#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct PickArgs {
  std::string robot;
  std::optional<std::array<double, 7>> place;       // x, y, z, qx, qy, qz, qw (cell frame)
  std::optional<std::array<double, 7>> scene_pose;  // the scene's frame in the cell frame
  double speed_scale = 0.0;                         // 0 = the cell's default
  double lift_m = 0.0;                              // 0 = the cell's default
  int deadline_ms = 120'000;
};

AddedCommand AddPickCommand(CLI::App& app, GraspctlArgs& args);
int RunPick(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
