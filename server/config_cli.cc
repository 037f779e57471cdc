// Command-line flags for every config key, generated from the field table.
#include <CLI/CLI.hpp>

#include <type_traits>
#include <utility>
#include <vector>

#include "server/config_fields.h"
#include "server/config_loader.h"

namespace graspd::server {
namespace {

CLI::Option* AddFlag(CLI::App& app, const ConfigField& field, ServerConfig& bound) {
  const std::string name = FlagNameForKey(field.key);
  const std::string help = std::string(field.help) + " [yaml: " + field.key + "]";
  return std::visit(
      [&](auto* target) -> CLI::Option* {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, LogFormat>) {
          return app
              .add_option_function<std::string>(
                  name,
                  [target](const std::string& v) {
                    *target = v == "json" ? LogFormat::kJson : LogFormat::kText;
                  },
                  help)
              ->check(CLI::IsMember({"text", "json"}))
              ->type_name("text|json")
              ->default_str(LogFormatName(*target));
        } else {
          return app.add_option(name, *target, help)->capture_default_str();
        }
      },
      field.ref(bound));
}

}  // namespace

CommandLineOutcome ParseServerCommandLine(int argc, const char* const* argv) {
  CLI::App app{
      "graspd: the grasp-planning gRPC server (graspd.v1.GraspPlanningService, "
      "grpc.health.v1.Health, server reflection).\n"
      "Settings come from the defaults shown, then --config FILE (YAML, keys as in "
      "[yaml: ...]), then the flags given here.\n"
      "SIGTERM/SIGINT: health turns NOT_SERVING, in-flight calls drain, exit 0.",
      "graspd"};
  std::string config_path;
  app.add_option("--config", config_path, "YAML config file (see server/graspd.example.yaml)")
      ->check(CLI::ExistingFile);
  ServerConfig flags;  // bound to the flags; defaults shown in --help
  std::vector<std::pair<const ConfigField*, CLI::Option*>> options;
  for (const ConfigField& field : ConfigFields()) {
    options.emplace_back(&field, AddFlag(app, field, flags));
  }

  CommandLineOutcome outcome;
  try {
    // CLI11 wants mutable argv; it does not write through it.
    app.parse(argc, const_cast<char**>(argv));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  } catch (const CLI::CallForHelp&) {
    outcome.message = app.help();
    return outcome;
  } catch (const CLI::ParseError& e) {
    outcome.exit_code = e.get_exit_code() == 0 ? 2 : e.get_exit_code();
    outcome.message = std::string("graspd: ") + e.what() + "\nRun with --help for the flags.";
    return outcome;
  }

  ServerConfig config;
  if (!config_path.empty()) {
    Result<ServerConfig> loaded = LoadServerConfigFile(config_path);
    if (!loaded.ok()) {
      outcome.exit_code = 2;
      outcome.message = "graspd: config: " + loaded.error().ToString();
      return outcome;
    }
    config = std::move(loaded).value();
  }
  for (const auto& [field, option] : options) {
    if (option->count() > 0) CopyConfigField(*field, flags, config);
  }
  if (MaybeError e = ValidateServerConfig(config)) {
    outcome.exit_code = 2;
    outcome.message = "graspd: invalid config: " + e->ToString();
    return outcome;
  }
  outcome.config = std::move(config);
  return outcome;
}

}  // namespace graspd::server
