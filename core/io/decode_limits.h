#pragma once
// Per-request bounds on what a decoder may expand its input to, checked from
// the header's declared sizes BEFORE any point or pixel buffer is allocated
// (a binary_compressed PCD expands up to 88x, a small PNG may declare 2^26
// pixels). A limit hit is ErrorCode::kResourceExhausted whose field is the
// limit's name as the caller spells it (the server passes its config keys,
// e.g. "limits.max_decoded_points"), so core stays free of server knowledge.
// A value type; `admit` is called on the decoding thread.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace graspd {

struct DecodeLimits {
  std::uint64_t max_points = 0;  // declared points of a cloud file; 0 = no limit
  std::uint64_t max_pixels = 0;  // width*height of one image; 0 = the built-in 2^26
  std::string max_points_name = "max_points";
  std::string max_pixels_name = "max_pixels";
  // When set, called once per decode with the bytes the decoded result will
  // hold (an upper bound), after the header is checked and before allocating;
  // an error it returns ends the decode unchanged (e.g. a shared memory budget
  // that is full). Whatever it reserves is the caller's to release.
  std::function<MaybeError(std::uint64_t decoded_bytes)> admit;
};

// Upper bound of the bytes a decoded PointCloud holds per point: xyz, rgb and
// normals (what ReadPcd/ReadPly/BackProjectRgbd can fill).
inline constexpr std::uint64_t kDecodedBytesPerPoint = 12 + 3 + 12;

// kResourceExhausted (field limits.max_points_name) when `points`, declared by
// the input named `field`, exceeds limits.max_points.
MaybeError CheckDeclaredPoints(std::uint64_t points, const DecodeLimits& limits,
                               const std::string& field);
// kResourceExhausted (field limits.max_pixels_name) when width*height exceeds
// limits.max_pixels.
MaybeError CheckDeclaredPixels(std::uint32_t width, std::uint32_t height,
                               const DecodeLimits& limits, const std::string& field);
// CheckDeclaredPixels on the size a PNG (IHDR) or JPEG (SOFn) header declares,
// read without decoding; nothing when the bytes are neither (the decoder then
// reports them).
MaybeError CheckEncodedImagePixels(std::string_view png_or_jpeg, const DecodeLimits& limits,
                                   const std::string& field);
// limits.admit(decoded_bytes) when set, else nothing.
MaybeError AdmitDecode(std::uint64_t decoded_bytes, const DecodeLimits& limits);

}  // namespace graspd
