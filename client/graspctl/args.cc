#include "client/graspctl/args.h"

#include <CLI/CLI.hpp>

#include <sstream>
#include <utility>
#include <vector>

#include "client/graspctl/command_table.h"

namespace graspd::graspctl {

ParseOutcome ParseGraspctlArgs(int argc, const char* const* argv) {
  GraspctlArgs a;
  CLI::App app{"graspctl: command-line client of the graspd grasp-planning server", "graspctl"};
  app.add_option("--server", a.server, "graspd address host:port")->capture_default_str();
  AddConnectionFlags(app, a.connection);
  app.require_subcommand(1);
  app.fallthrough();
  std::vector<std::pair<Command, AddedCommand>> added;
  for (const CommandSpec& spec : GraspctlCommands()) {
    added.emplace_back(spec.command, spec.add(app, a));
  }

  ParseOutcome outcome;
  try {
    // CLI11 takes a mutable argv but does not write through it.
    app.parse(argc, const_cast<char**>(argv));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  } catch (const CLI::CallForHelp& e) {
    // app.exit prints the help of the subcommand that asked for it.
    std::ostringstream out, err;
    app.exit(e, out, err);
    outcome.message = out.str();
    return outcome;
  } catch (const CLI::ParseError& e) {
    outcome.exit_code = 2;
    outcome.message = UsageError(e.what());
    return outcome;
  }
  std::string problem;
  for (const auto& [command, cmd] : added) {
    if (!cmd.app->parsed()) continue;
    a.command = command;
    if (cmd.finish) problem = cmd.finish();
    break;
  }
  if (problem.empty()) problem = FinishConnectionArgs(a.connection, a.server);
  if (!problem.empty()) {
    outcome.exit_code = 2;
    outcome.message = problem;
    return outcome;
  }
  outcome.args = std::move(a);
  return outcome;
}

}  // namespace graspd::graspctl
