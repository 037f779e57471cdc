#pragma once
// `graspctl make-scene --out FILE.pcd|FILE.ply [--seed N]`: writes the
// synthetic tabletop scene (binary PCD or PLY) locally; no server.

#include <cstdint>
#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct MakeSceneArgs {
  std::string out_path;
  std::uint64_t seed = 7;
};

AddedCommand AddMakeSceneCommand(CLI::App& app, GraspctlArgs& args);
int RunMakeScene(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
