#pragma once
// Pending frames (encoded bytes as they arrived) → core CaptureFrames, on a
// planning worker: JPEG/PNG colour decoded to RGB8 (EXIF orientation ignored:
// the intrinsics describe the pixels as stored), optional depth decoded to
// metres. Frames decode in parallel (OpenCV's pool); each frame's bytes are
// released once decoded. INVALID_ARGUMENT naming "frames[i].image" (not a PNG
// or JPEG, does not decode, or a size other than the camera's) or
// "frames[i].depth..." — the lowest such i when several fail.
// DEADLINE_EXCEEDED / CANCELLED from `stop`. Thread-safe per call.

#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/common/result.h"
#include "core/common/stop_token.h"
#include "server/capture/capture_request.h"

namespace graspd::server {

Result<std::vector<CaptureFrame>> DecodeCaptureFrames(std::vector<PendingCaptureFrame>& pending,
                                                      const CaptureCameraModel& camera,
                                                      const StopToken& stop = {});

}  // namespace graspd::server
