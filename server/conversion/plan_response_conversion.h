#pragma once
// Core PlanResult → PlanGraspsResponse. Every geometric message carries the
// scene's frame_id; poses as position + quaternion (x, y, z, w). Thread-safe.

#include <string>
#include <vector>

#include "core/arms/arm_selector.h"
#include "core/detection/object_detector.h"

#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::server {

// Fills objects, grasps, support_plane, input_points, reason and appends the
// planner's stage timings; leaves request_id, total_ms and earlier stages to
// the caller.
void FillPlanResponse(const PlanResult& result, const std::string& frame_id, v1::Planner planner,
                      v1::PlanGraspsResponse& response);

void ToProtoGrasp(const Grasp& grasp, const std::string& frame_id, v1::Grasp& out);
void ToProtoBox(const OrientedBox& box, const std::string& frame_id, v1::OrientedBox& out);
void ToProtoImageBox(const ImageBox& box, v1::ImageBox& out);
void ToProtoDetection(const Detection& detection, v1::Detection& out);
// `arms` are the ones the choice was made among (for their names).
void FillArmChoice(const ArmChoice& choice, const std::vector<ArmDescription>& arms,
                   v1::ArmChoice& out);
void AddStageTiming(const std::string& stage, double ms, v1::PlanGraspsResponse& response);

}  // namespace graspd::server
