#include "core/io/decode_limits.h"

#include "core/io/image_header.h"

namespace graspd {

MaybeError CheckDeclaredPoints(std::uint64_t points, const DecodeLimits& limits,
                               const std::string& field) {
  if (limits.max_points == 0 || points <= limits.max_points) return std::nullopt;
  return Error{ErrorCode::kResourceExhausted, limits.max_points_name,
               field + " declares " + std::to_string(points) + " points, more than the " +
                   std::to_string(limits.max_points) + " allowed per request"};
}

MaybeError CheckDeclaredPixels(std::uint32_t width, std::uint32_t height,
                               const DecodeLimits& limits, const std::string& field) {
  const std::uint64_t pixels = std::uint64_t{width} * height;
  if (limits.max_pixels == 0 || pixels <= limits.max_pixels) return std::nullopt;
  return Error{ErrorCode::kResourceExhausted, limits.max_pixels_name,
               field + " declares " + std::to_string(width) + "x" + std::to_string(height) + " = " +
                   std::to_string(pixels) + " pixels, more than the " +
                   std::to_string(limits.max_pixels) + " allowed per image"};
}

MaybeError CheckEncodedImagePixels(std::string_view png_or_jpeg, const DecodeLimits& limits,
                                   const std::string& field) {
  io_internal::ImageSize size;
  if (!io_internal::SniffImageSize(png_or_jpeg, size)) return std::nullopt;
  return CheckDeclaredPixels(size.width, size.height, limits, field);
}

MaybeError AdmitDecode(std::uint64_t decoded_bytes, const DecodeLimits& limits) {
  if (!limits.admit) return std::nullopt;
  return limits.admit(decoded_bytes);
}

}  // namespace graspd
