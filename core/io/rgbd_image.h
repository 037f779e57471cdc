#pragma once
// Depth (+ optional registered colour) images to an organized point cloud in
// the camera frame C (x right, y down, z forward; metres).
// Thread-safe (no shared state).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/io/decode_limits.h"

namespace graspd {

struct PinholeIntrinsics {
  std::uint32_t width_px = 0, height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
};

enum class ImageEncoding { kRgb8, kDepthU16, kDepthF32, kPng, kJpeg };

struct ImageView {
  std::uint32_t width_px = 0, height_px = 0;  // ignored (taken from the file) for PNG/JPEG
  ImageEncoding encoding = ImageEncoding::kDepthU16;
  std::string_view data;         // not owned
  double depth_scale_m = 0.001;  // metres per unit for 16-bit depth
};

// Decoded images: colour as RGB8 row-major, depth as metres row-major (0 or
// NaN = no return). Both have the intrinsics' size.
struct ColorImage {
  std::uint32_t width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgb;  // width_px * height_px * 3 bytes
};
struct DepthImage {
  std::uint32_t width_px = 0, height_px = 0;
  std::vector<float> depth_m;  // width_px * height_px values
  float at(std::uint32_t u, std::uint32_t v) const {
    return depth_m[std::size_t{v} * width_px + u];
  }
};
struct RgbdImages {
  DepthImage depth;
  std::optional<ColorImage> color;
  PinholeIntrinsics intrinsics;
};

// Validates and decodes as RgbdToCloud does (same errors, same field names)
// without back-projecting. `limits.max_pixels` bounds the intrinsics' (and so
// every image's) width*height: RESOURCE_EXHAUSTED naming the limit, checked
// before any decode; `limits.admit` hears the bytes the decoded images and
// their back-projected cloud will hold.
Result<RgbdImages> DecodeRgbd(const ImageView& depth, const ImageView* color,
                              const PinholeIntrinsics& intrinsics,
                              const std::string& field_prefix = "rgbd",
                              const DecodeLimits& limits = DecodeLimits());

// The organized camera-frame cloud of decoded images (colours when present).
PointCloud BackProjectRgbd(const RgbdImages& images);

// Back-projects every pixel: p_CP = ((u - cx) z / fx, (v - cy) z / fy, z); a
// zero, NaN or negative depth gives a NaN point. PNG depth must be 16-bit
// single-channel. INVALID_ARGUMENT naming "<prefix>.depth.data" /
// "<prefix>.intrinsics.fx_px" / "<prefix>.color.width_px" ... for a size that
// does not match, a non-positive focal length, an undecodable image or a
// colour image whose size differs from the depth image. PNG/JPEG sizes are
// read from the file header and checked before decoding, and intrinsics above
// 2^26 pixels are refused, so a hostile header cannot force a huge allocation.
Result<PointCloud> RgbdToCloud(const ImageView& depth, const ImageView* color,
                               const PinholeIntrinsics& intrinsics,
                               const std::string& field_prefix = "rgbd",
                               const DecodeLimits& limits = DecodeLimits());

}  // namespace graspd
