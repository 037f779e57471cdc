#pragma once
// The models graspd loads once at start-up and shares between calls: the
// object detector (optional), the class → segmentation method table, and the
// depth grasp planners (the network when one is configured, the analytic one
// always). Immutable after Load; every member is thread-safe to use
// concurrently.

#include <memory>

#include "core/common/result.h"
#include "core/detection/object_detector.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/object_segmentation/class_method_table.h"
#include "server/config/server_config.h"

namespace graspd::server {

struct PipelineModels {
  std::unique_ptr<ObjectDetector> detector;       // null: none configured
  ClassMethodTable segmentation_table;            // built-in unless configured
  std::unique_ptr<DepthGraspPlanner> generative;  // null: none configured
  std::unique_ptr<DepthGraspPlanner> analytic;    // always set

  // The network when there is one, else the analytic planner.
  const DepthGraspPlanner& depth_planner() const { return generative ? *generative : *analytic; }

  // FAILED_PRECONDITION / INVALID_ARGUMENT naming the config key for a
  // configured model that does not load.
  static Result<std::shared_ptr<const PipelineModels>> Load(const ServerConfig& config);
};

// FAILED_PRECONDITION naming "target.class_name" when no detector is loaded.
Result<const ObjectDetector*> RequireDetector(const PipelineModels& models);

}  // namespace graspd::server
