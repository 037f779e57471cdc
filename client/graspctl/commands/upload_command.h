#pragma once
// `graspctl upload FILE [--name NAME] [--deadline-ms MS]`: uploads a PCD/PLY
// scene (UploadScene, with a progress bar on a terminal) and prints the name
// to plan on it by (`plan --scene NAME`).

#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct UploadArgs {
  std::string path;
  std::string name;  // "" = the server picks one
  int deadline_ms = 120'000;
};

AddedCommand AddUploadCommand(CLI::App& app, GraspctlArgs& args);
int RunUpload(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
