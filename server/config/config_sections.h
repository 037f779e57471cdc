#pragma once
// Start-up checks of ServerConfig, one per config section: the first component
// of a key ("planner" for "planner.voxel_size_m"; "" for the top-level keys).
// Each check returns INVALID_ARGUMENT whose field is the full key; core
// validators that name the bare member get the section prefix here.
// ValidateServerConfig runs them all. Internal to server/.

#include <vector>

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

struct ConfigSectionCheck {
  const char* section;  // "planner"; "" = the top-level keys
  // nullptr where no value can be rejected before start-up: the section holds
  // only file paths, read and checked by GraspdServer::Start (exit 1).
  MaybeError (*check)(const ServerConfig& config);
};

// Every section that ConfigFields() has a key in, in validation order.
const std::vector<ConfigSectionCheck>& ConfigSectionChecks();

}  // namespace graspd::server
