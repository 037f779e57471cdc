#pragma once
// A capture on disk → what graspctl capture uploads: the request header and
// either frames (each with its camera-to-world matrix as written, the encoded
// image bytes as they are on disk, optional depth PNG and feature points) or
// a PLY file's bytes. Images are not decoded here; the server does that.
// Thread-safe (no shared state).

#include <cstdint>
#include <string>
#include <vector>

#include "client/graspd_client.h"
#include "core/common/result.h"
#include "graspd/v1/capture_service.pb.h"

namespace graspd::graspctl {

struct CaptureUpload {
  graspd::v1::ReconstructCaptureHeader header;
  std::vector<client::CaptureUploadFrame> frames;  // empty for a cloud capture
  std::string cloud_ply;                           // a cloud capture's bytes
  std::vector<std::string> skipped;                // "images/0005.jpg: listed but missing"
  std::string source;                              // "transforms.json, 50 frames" / "PLY cloud"
};

// `path` as for CaptureArgs; `meters_per_unit` 0 = what the capture states
// (else 1); `max_frames` 0 = all. NOT_FOUND for a missing
// path or image, INVALID_ARGUMENT as the capture readers (core/capture/files/capture_files.h).
Result<CaptureUpload> LoadCaptureUpload(const std::string& path, double meters_per_unit,
                                        std::uint32_t max_frames);

}  // namespace graspd::graspctl
