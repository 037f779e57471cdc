#pragma once
// Loading ServerConfig: defaults, then a YAML file (--config FILE), then
// command-line flags, each overriding the one before. The YAML keys mirror the
// struct ("planner.voxel_size_m" is `planner: {voxel_size_m: ...}`); an unknown
// key is an error naming it. Thread-safe (no shared state).

#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "server/server_config.h"

namespace graspd::server {

// Applies the keys present in `yaml_text` over `base`. INVALID_ARGUMENT with
// field = the dotted key for an unknown key or a value of the wrong type; field
// "config" for text that is not YAML or not a mapping.
Result<ServerConfig> ParseServerConfigYaml(std::string_view yaml_text,
                                           const ServerConfig& base = {});
Result<ServerConfig> LoadServerConfigFile(const std::string& path);

struct CommandLineOutcome {
  std::optional<ServerConfig> config;  // set when the server should start
  int exit_code = 0;                   // when `config` is empty: exit with this
  std::string message;                 // --help text, or the error to print
};

// `graspd [--config FILE] [--<key> VALUE ...]`: one flag per config key (see
// `graspd --help`). The result is validated (ValidateServerConfig).
CommandLineOutcome ParseServerCommandLine(int argc, const char* const* argv);

}  // namespace graspd::server
