#pragma once
// The core pipelines' configs assembled from the server's config sections
// (server/config/server_config.h), in one place so every call that runs a pipeline
// runs it with the same parameters. Pure functions.

#include "core/pipelines/capture/capture_pipeline.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "server/config/server_config.h"

namespace graspd::server {

// Pipeline B: the segmentation and antipodal sections, segmentation_threads.
DetectionPlannerConfig DetectionConfigFrom(const ServerConfig& config);

// Pipeline D (CaptureService, PlanGrasps' PLANNER_MULTI_VIEW): the capture
// section's defaults (knn_k, knn_epsilon_m, plane_distance_m, view_count,
// max_grasps_per_view); the rest as core's CaptureOptions.
CaptureOptions CaptureOptionsFrom(const ServerConfig& config);

}  // namespace graspd::server
