#pragma once
// The shape every graspctl command has. A command file in
// client/graspctl/commands/ exposes exactly two functions,
//   AddedCommand Add<Name>Command(CLI::App& app, GraspctlArgs& args);
//   int Run<Name>(const GraspctlArgs& args, std::ostream& out, std::ostream& err);
// and is listed once in command_table.cc. Add<Name>Command adds the subcommand
// to `app` with its options bound to `args`; `finish`, called only when that
// subcommand was parsed, converts what CLI11 left as text and checks the flags
// together. Run writes results to `out`, errors to `err`, and returns the exit
// code (commands.h).

#include <functional>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace graspd::graspctl {

struct GraspctlArgs;

struct AddedCommand {
  CLI::App* app = nullptr;
  // "" when usable, else UsageError(...); empty when there is nothing to check.
  std::function<std::string()> finish;
};

// "error: INVALID_ARGUMENT: <what>", the text of every usage error (exit 2).
inline std::string UsageError(const std::string& what) {
  std::string text = "error: INVALID_ARGUMENT: ";
  text.append(what);
  return text;
}

}  // namespace graspd::graspctl
