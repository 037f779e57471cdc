#pragma once
// Core CaptureResult → ReconstructCaptureResponse: the object cloud as packed
// x, y, z float32 (+ rgb), the ground plane (when one was found), the object
// box (when there is an object), per-view grasps and the best overall, stage
// timings, warnings and the reason. Every geometric message carries
// `frame_id`. When the packed cloud would not fit in `max_cloud_bytes` it is
// left out with a warning (num_points still counts it). Thread-safe.

#include <cstdint>
#include <string>

#include "core/pipelines/capture/capture_pipeline.h"
#include "graspd/v1/capture_service.pb.h"

namespace graspd::server {

void FillCaptureResponse(const CaptureResult& result, const std::string& frame_id,
                         std::uint64_t max_cloud_bytes, v1::ReconstructCaptureResponse& response);

void AddCaptureTiming(const std::string& stage, double ms,
                      v1::ReconstructCaptureResponse& response);

}  // namespace graspd::server
