#pragma once
// Config keys renamed so that every key is its member's path in ServerConfig
// (issue 22). The old spelling is still read, as a YAML key and as a flag,
// until the next release; each use is reported once (config_loader.h) and
// graspd logs a warning naming the old and the new key. Internal to server/.

#include <vector>

namespace graspd::server {

struct DeprecatedConfigKey {
  const char* old_key;  // "limits.max_grasps"
  const char* new_key;  // "default_max_grasps", a key of ConfigFields()
};

const std::vector<DeprecatedConfigKey>& DeprecatedConfigKeys();

}  // namespace graspd::server
