#pragma once
// Class-name files and darknet .cfg fields the detector needs at load time.
// Internal to core/detection. Thread-safe (no shared state).

#include <string>
#include <vector>

#include "core/common/result.h"

namespace graspd::detection_internal {

// One class name per line; CR (Windows line ends) and trailing blank lines are
// dropped, so "coco.names" gives exactly 80 names. FAILED_PRECONDITION naming
// `field` when the file cannot be read, holds no names, or has a blank line in
// the middle (the ids after it would shift).
Result<std::vector<std::string>> ReadClassNames(const std::string& path, const std::string& field);

// Network input size of a darknet .cfg: `width` and `height` of its [net]
// (or [network]) section.
struct DarknetInputSize {
  int width_px = 0, height_px = 0;
};

// FAILED_PRECONDITION naming `field` when the file cannot be read or its
// [net] section lacks a positive width or height.
Result<DarknetInputSize> ReadDarknetInputSize(const std::string& path, const std::string& field);

}  // namespace graspd::detection_internal
