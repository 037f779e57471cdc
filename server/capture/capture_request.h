#pragma once
// ReconstructCapture's messages → core inputs, validated as they arrive (on
// the gRPC thread; nothing here decodes pixels). The header becomes the
// capture's settings (camera, pose convention, scale, gripper, options with
// the server's defaults); each frame header becomes a pending frame whose
// image bytes follow in chunks. Errors name the field: INVALID_ARGUMENT for
// malformed values ("header.camera.intrinsics.fx_px", "frames[3].camera_to_world"),
// RESOURCE_EXHAUSTED naming the `capture.*` limit that was exceeded.
// Thread-safe (pure functions).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/capture/files/capture_files.h"
#include "core/common/result.h"
#include "core/pipelines/capture/capture_pipeline.h"
#include "graspd/v1/capture_service.pb.h"
#include "server/config/server_config.h"

namespace graspd::server {

struct CaptureSettings {
  CaptureInput input;  // frame_id, camera, up_W, gripper; frames / cloud_W filled later
  CaptureOptions options;
  CapturePoseConvention convention = CapturePoseConvention::kOpenGl;
  double meters_per_unit = 1.0;
  std::uint32_t frame_count = 0;       // > 0 for a frames capture
  std::uint64_t cloud_size_bytes = 0;  // > 0 for a cloud capture
  bool is_cloud() const { return cloud_size_bytes > 0; }
};

// A frame whose header arrived; its encoded image is collected chunk by chunk.
struct PendingCaptureFrame {
  std::string name;
  Pose X_WC = Pose::Identity();  // OpenCV axes, metres
  std::uint64_t image_size_bytes = 0;
  std::string image_bytes;                    // grows to image_size_bytes
  std::optional<v1::Image> depth;             // validated, decoded on the worker
  std::vector<CaptureFeaturePoint> features;  // metres
  bool complete() const { return image_bytes.size() == image_size_bytes; }
  // What the frame makes the server hold once complete (image + depth payload).
  std::uint64_t held_bytes() const { return image_size_bytes + (depth ? depth->data().size() : 0); }
};

Result<CaptureSettings> ConvertCaptureHeader(const v1::ReconstructCaptureHeader& header,
                                             const ServerConfig& config);

// `ordinal` is the frame's place in the stream (frames[ordinal] in errors);
// `held_bytes_so_far` what the earlier frames hold (for capture.max_total_bytes). The header's
// depth image is moved out of `frame`.
Result<PendingCaptureFrame> ConvertFrameHeader(v1::CaptureFrameHeader& frame,
                                               const CaptureSettings& settings, std::size_t ordinal,
                                               std::uint64_t held_bytes_so_far,
                                               const CaptureConfig& limits);

// "frames[3]" — the prefix of every per-frame field name.
std::string FrameField(std::size_t ordinal);

}  // namespace graspd::server
