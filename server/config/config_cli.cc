// Command-line flags for every config key, generated from the field table,
// and the deprecated flags of renamed keys (config_deprecated_keys.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

#include "server/config/config_deprecated_keys.h"
#include "server/config/config_fields.h"
#include "server/config/config_loader.h"

namespace graspd::server {
namespace {

constexpr const char* kDeprecatedGroup = "Deprecated (removed in the next release)";

CLI::Option* AddFlag(CLI::App& app, const std::string& name, const std::string& help,
                     const ConfigField& field, ServerConfig& bound) {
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

struct FlagOption {
  const ConfigField* field;
  CLI::Option* option;
  const DeprecatedConfigKey* deprecated;  // set for a deprecated flag
};

// One flag per field; plus, per renamed key whose flag name changed, its old
// flag bound to the same member and excluded with the new one.
std::vector<FlagOption> AddFlags(CLI::App& app, ServerConfig& bound) {
  std::vector<FlagOption> flags;
  std::map<std::string, FlagOption> by_key;
  for (const ConfigField& field : ConfigFields()) {
    const std::string help =
        std::string(field.help).append(" [yaml: ").append(field.key).append("]");
    FlagOption flag{&field, AddFlag(app, FlagNameForKey(field.key), help, field, bound), nullptr};
    flags.push_back(flag);
    by_key.emplace(field.key, flag);
  }
  for (const DeprecatedConfigKey& d : DeprecatedConfigKeys()) {
    const std::string old_flag = FlagNameForKey(d.old_key);
    const std::string new_flag = FlagNameForKey(d.new_key);
    if (old_flag == new_flag) continue;  // only the YAML spelling changed
    const FlagOption& current = by_key.at(d.new_key);
    const std::string help = std::string("deprecated: use ").append(new_flag);
    CLI::Option* option = AddFlag(app, old_flag, help, *current.field, bound);
    option->group(kDeprecatedGroup)->excludes(current.option);
    flags.push_back({current.field, option, &d});
  }
  return flags;
}

void NoteOnce(std::vector<DeprecatedName>& notes, DeprecatedName note) {
  if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(std::move(note));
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
  const std::vector<FlagOption> options = AddFlags(app, flags);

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
  std::vector<DeprecatedName> deprecated;
  if (!config_path.empty()) {
    Result<ServerConfig> loaded = LoadServerConfigFile(config_path, &deprecated);
    if (!loaded.ok()) {
      outcome.exit_code = 2;
      outcome.message = "graspd: config: " + loaded.error().ToString();
      return outcome;
    }
    config = std::move(loaded).value();
  }
  for (const FlagOption& flag : options) {
    if (flag.option->count() == 0) continue;
    CopyConfigField(*flag.field, flags, config);
    if (flag.deprecated != nullptr) {
      NoteOnce(deprecated, {FlagNameForKey(flag.deprecated->old_key),
                            FlagNameForKey(flag.deprecated->new_key)});
    }
  }
  if (MaybeError e = ValidateServerConfig(config)) {
    outcome.exit_code = 2;
    outcome.message = "graspd: invalid config: " + e->ToString();
    return outcome;
  }
  outcome.config = std::move(config);
  outcome.deprecated = std::move(deprecated);
  return outcome;
}

}  // namespace graspd::server
