#pragma once
// Limits and defaults of CaptureService.ReconstructCapture (the `capture.*`
// config section). A value type; the byte limits bound what one stream may
// make the server hold (the encoded images are kept until the stream ends).
// Exceeding a limit is RESOURCE_EXHAUSTED naming it; request options left at
// zero take the defaults here.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace graspd::server {

struct CaptureConfig {
  std::uint32_t max_frames = 300;               // frames per capture
  std::int64_t max_image_bytes = 32LL << 20;    // one encoded JPEG/PNG (32 MiB)
  std::int64_t max_total_bytes = 1024LL << 20;  // all images of one capture (1 GiB)
  std::int64_t max_cloud_bytes = 256LL << 20;   // a cloud capture's PLY (256 MiB)
  // What all open captures declared together (their images or PLY are held
  // until each stream ends); over it a capture is refused (1 GiB).
  std::int64_t max_total_bytes_all_captures = 1024LL << 20;
  std::uint32_t default_knn_k = 10;               // outlier test neighbours
  double default_knn_epsilon_m = 0.005;           // outlier mean-distance threshold, m
  double default_plane_distance_m = 0.005;        // RANSAC ground-plane inlier distance, m
  std::uint32_t default_view_count = 9;           // virtual views (1 top-down + around)
  std::uint32_t default_max_grasps_per_view = 4;  // grasps kept per view
};

// INVALID_ARGUMENT naming "capture.<key>" for a value the service cannot run with.
inline MaybeError ValidateCaptureConfig(const CaptureConfig& c) {
  const auto positive = [](bool ok, const char* key) -> MaybeError {
    if (ok) return std::nullopt;
    return InvalidArgument(std::string("capture.") + key, "must be positive");
  };
  if (auto e = positive(c.max_frames > 0, "max_frames")) return e;
  if (auto e = positive(c.max_image_bytes > 0, "max_image_bytes")) return e;
  if (auto e = positive(c.max_total_bytes > 0, "max_total_bytes")) return e;
  if (auto e = positive(c.max_cloud_bytes > 0, "max_cloud_bytes")) return e;
  if (auto e = positive(c.max_total_bytes_all_captures > 0, "max_total_bytes_all_captures"))
    return e;
  if (auto e = positive(c.default_knn_k > 0, "default_knn_k")) return e;
  if (auto e = positive(c.default_knn_epsilon_m > 0, "default_knn_epsilon_m")) return e;
  if (auto e = positive(c.default_plane_distance_m > 0, "default_plane_distance_m")) return e;
  if (auto e = positive(c.default_view_count > 0, "default_view_count")) return e;
  return positive(c.default_max_grasps_per_view > 0, "default_max_grasps_per_view");
}

}  // namespace graspd::server
