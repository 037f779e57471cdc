// graspctl: the command-line client of graspd (the commands: client/graspctl/commands/).
#include <iostream>

#include "client/graspctl/args.h"
#include "client/graspctl/commands.h"

int main(int argc, char** argv) {
  graspd::graspctl::ParseOutcome parsed = graspd::graspctl::ParseGraspctlArgs(argc, argv);
  if (!parsed.args) {
    (parsed.exit_code == 0 ? std::cout : std::cerr)
        << parsed.message << (parsed.message.ends_with('\n') ? "" : "\n");
    return parsed.exit_code;
  }
  return graspd::graspctl::RunGraspctl(*parsed.args, std::cout, std::cerr);
}
