#pragma once
// An 8-bit single-channel image (row-major, no padding) and a decoder from
// PNG/JPEG bytes. Thread-safe (no shared state).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace graspd {

struct GrayImage {
  std::uint32_t width_px = 0, height_px = 0;
  std::vector<std::uint8_t> pixels;  // width_px * height_px bytes, row by row
};

// Decodes PNG or JPEG of any channel count or bit depth to 8-bit grey
// (OpenCV's IMREAD_GRAYSCALE: luminance, 16-bit scaled down). The size is read
// from the file header before decoding and images over 2^26 pixels are
// refused, so a hostile header cannot force a huge allocation.
// INVALID_ARGUMENT naming `field` for empty or undecodable bytes or a zero or
// oversized image.
Result<GrayImage> DecodeGrayImage(std::string_view png_or_jpeg_bytes, const std::string& field);

}  // namespace graspd
