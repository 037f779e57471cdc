// Bytes as the bridge's cell file (YAML), parsed by ParseCellConfig as
// graspd-bridge --cell reads it. Invariant: a parsed cell passes
// ValidateCellConfig and has a robot name and at least one arm.
#include <cstdint>
#include <string>

#include "core/common/check.h"
#include "robot_bridge/bridge/cell/cell_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  graspd::Result<graspd::bridge::CellConfig> cell = graspd::bridge::ParseCellConfig(text);
  if (!cell.ok()) return 0;
  GRASPD_CHECK(!graspd::bridge::ValidateCellConfig(*cell).has_value());
  GRASPD_CHECK(!cell->robot_name.empty() && !cell->arms.empty());
  return 0;
}
