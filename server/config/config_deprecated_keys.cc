#include "server/config/config_deprecated_keys.h"

namespace graspd::server {

const std::vector<DeprecatedConfigKey>& DeprecatedConfigKeys() {
  static const std::vector<DeprecatedConfigKey> kKeys = {
      {"keepalive.time_ms", "keepalive_time_ms"},
      {"keepalive.timeout_ms", "keepalive_timeout_ms"},
      {"keepalive.permit_without_calls", "keepalive_permit_without_calls"},
      {"log.format", "log_format"},
      {"log.level", "log_level"},
      {"limits.max_grasps", "default_max_grasps"},
      {"limits.max_objects", "default_max_objects"},
      {"detector.weights", "detector.model_path"},
      {"detector.cfg", "detector.config_path"},
      {"detector.names", "detector.names_path"},
      {"segmentation.table", "segmentation_table"},
      {"segmentation.threads", "segmentation_threads"},
  };
  return kKeys;
}

}  // namespace graspd::server
