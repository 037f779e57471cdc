#pragma once
// The core pipelines' configs assembled from the server's config sections
// (server/config/server_config.h), in one place so every call that runs a pipeline
// runs it with the same parameters. Pure functions.

#include "core/pipelines/detection/detection_pipeline.h"
#include "server/config/server_config.h"

namespace graspd::server {

// Pipeline B: the segmentation and antipodal sections, segmentation_threads.
DetectionPlannerConfig DetectionConfigFrom(const ServerConfig& config);

}  // namespace graspd::server
