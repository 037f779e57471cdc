#pragma once
// Runs the pipeline a PlanGrasps request was routed to (PlanRoute) on a
// planning worker: decodes the scene, calls core, and chooses the arm when the
// request named arms. Thread-safe (reads the request and the shared models).

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/stop_token.h"
#include "core/detection/object_detector.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/service_context.h"
#include "server/conversion/plan_request_conversion.h"

namespace graspd::server {

struct PlanOutcome {
  PlanResult plan;
  std::vector<Detection> detections;  // pipelines B and C with a class target
  std::string frame_id;               // the scene's
  double decode_ms = 0.0;
  std::optional<ArmChoice> arm_choice;  // when the request named arms
};

// Errors of decoding (INVALID_ARGUMENT, NOT_FOUND, RESOURCE_EXHAUSTED for the
// limits.max_decoded_* limits), of the pipeline, and FAILED_PRECONDITION when a
// class target needs a detector and none is loaded. `client` (ClientIdentity)
// owns the scenes a scene_name may name. The decoded scene's bytes are held
// against limits.max_decoded_bytes_in_flight until this returns.
Result<PlanOutcome> RunPlanPipeline(const v1::PlanGraspsRequest& request,
                                    const PlanSettings& settings, const ServiceContext& service,
                                    const std::string& client, const StopToken& stop);

}  // namespace graspd::server
