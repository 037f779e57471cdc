#pragma once
// Loading ServerConfig: defaults, then a YAML file (--config FILE), then
// command-line flags, each overriding the one before. The YAML keys are the
// members' paths ("planner.voxel_size_m" is `planner: {voxel_size_m: ...}`); an
// unknown key is an error naming it. A key renamed in this release is still
// read under its old name and reported as deprecated. Thread-safe (no shared
// state).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

// A deprecated spelling the input used: a YAML key ("log.format") or a flag
// ("--detector-weights"), and the name that replaces it ("log_format").
struct DeprecatedName {
  std::string old_name;
  std::string new_name;
  bool operator==(const DeprecatedName&) const = default;
};

// Applies the keys present in `yaml_text` over `base`. INVALID_ARGUMENT with
// field = the dotted key for an unknown key or a value of the wrong type, or a
// key given both under its deprecated and its new name; field "config" for
// text that is not YAML or not a mapping. Each deprecated key used is appended
// once to `deprecated` when given.
Result<ServerConfig> ParseServerConfigYaml(std::string_view yaml_text,
                                           const ServerConfig& base = {},
                                           std::vector<DeprecatedName>* deprecated = nullptr);
Result<ServerConfig> LoadServerConfigFile(const std::string& path,
                                          std::vector<DeprecatedName>* deprecated = nullptr);

struct CommandLineOutcome {
  std::optional<ServerConfig> config;  // set when the server should start
  int exit_code = 0;                   // when `config` is empty: exit with this
  std::string message;                 // --help text, or the error to print
  // Deprecated keys and flags used, each once; graspd logs a warning for each.
  std::vector<DeprecatedName> deprecated;
};

// `graspd [--config FILE] [--<key> VALUE ...]`: one flag per config key (see
// `graspd --help`), plus the deprecated flags of renamed keys (an error when
// given together with the new flag). The result is validated
// (ValidateServerConfig).
CommandLineOutcome ParseServerCommandLine(int argc, const char* const* argv);

}  // namespace graspd::server
