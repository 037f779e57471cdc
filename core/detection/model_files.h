#pragma once
// The detector's model files read without OpenCV: class names, the darknet
// .cfg's input size, the darknet .weights header.
// Internal to core/detection. Thread-safe (no shared state).

#include <cstdint>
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

// Bytes of weight data in a darknet .weights file: its size less the header
// (major, minor, revision as int32, then images seen as uint64 from format 0.2
// on, else uint32). OpenCV 4.6 reads past the end of a truncated file without
// complaint, so the loader compares this with what the layers hold.
// FAILED_PRECONDITION naming `field` when the file cannot be read or is
// shorter than its header.
Result<std::uint64_t> ReadDarknetPayloadBytes(const std::string& path, const std::string& field);

}  // namespace graspd::detection_internal
