#pragma once
// The table of every ServerConfig member by its YAML key, which is the
// member's path ("planner.voxel_size_m" is ServerConfig::planner.voxel_size_m).
// YAML loading, command-line flags and --help are all generated from this one
// table, so a member cannot be settable in one place and missing in another.
// Renamed keys still read under their old names: config_deprecated_keys.h.
// Internal to server/ (config_loader.h is the public entry point).

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "server/config/server_config.h"

namespace graspd::server {

using ConfigFieldRef = std::variant<int*, std::int64_t*, std::uint32_t*, std::uint64_t*, double*,
                                    float*, bool*, std::string*, LogFormat*>;

struct ConfigField {
  const char* key;   // dotted member path; the flag is "--" + key with '.' and '_' as '-'
  const char* help;  // one line, units included
  ConfigFieldRef (*ref)(ServerConfig& config);
};

const std::vector<ConfigField>& ConfigFields();

// "--planner-voxel-size-m" for "planner.voxel_size_m".
std::string FlagNameForKey(const std::string& key);

// Copies the member `field` names from `src` to `dst`.
void CopyConfigField(const ConfigField& field, ServerConfig& src, ServerConfig& dst);

}  // namespace graspd::server
