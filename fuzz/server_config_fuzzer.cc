// Bytes as graspd's --config YAML file, parsed by ParseServerConfigYaml over
// the defaults as graspd reads it, then ValidateServerConfig as start-up runs
// it. Invariant: applying the same text again over the parsed configuration
// succeeds too (the keys are plain assignments, not order- or base-dependent).
#include <cstdint>
#include <string_view>

#include "core/common/check.h"
#include "server/config/config_loader.h"
#include "server/config/server_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  graspd::Result<graspd::server::ServerConfig> config = graspd::server::ParseServerConfigYaml(text);
  if (!config.ok()) return 0;
  (void)graspd::server::ValidateServerConfig(*config);
  GRASPD_CHECK(graspd::server::ParseServerConfigYaml(text, *config).ok());
  return 0;
}
