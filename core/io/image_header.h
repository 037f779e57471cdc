#pragma once
// Reads an encoded image's pixel size from its header without decoding it, so
// a mismatched or absurd size is rejected before any pixel buffer is
// allocated. Internal to core/io.

#include <cstdint>
#include <string_view>

namespace graspd::io_internal {

struct ImageSize {
  std::uint32_t width = 0, height = 0;
};

// PNG (IHDR) and baseline/progressive JPEG (SOFn); false when `bytes` is
// neither or the header is cut short.
bool SniffImageSize(std::string_view bytes, ImageSize& size);

}  // namespace graspd::io_internal
