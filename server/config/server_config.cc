#include "server/config/server_config.h"

#include <algorithm>
#include <thread>

#include "server/config/config_sections.h"

namespace graspd::server {

int EffectiveWorkerThreads(const ServerConfig& config) {
  if (config.worker_threads > 0) return config.worker_threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

const char* LogFormatName(LogFormat format) { return format == LogFormat::kJson ? "json" : "text"; }

MaybeError ValidateServerConfig(const ServerConfig& config) {
  for (const ConfigSectionCheck& section : ConfigSectionChecks()) {
    if (section.check == nullptr) continue;
    if (MaybeError e = section.check(config)) return e;
  }
  return std::nullopt;
}

}  // namespace graspd::server
