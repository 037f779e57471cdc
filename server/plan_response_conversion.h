#pragma once
// Core PlanResult → PlanGraspsResponse. Every geometric message carries the
// scene's frame_id; poses as position + quaternion (x, y, z, w). Thread-safe.

#include <string>

#include "core/planning/tabletop_planner.h"
#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::server {

// Fills objects, grasps, support_plane, input_points, reason and appends the
// planner's stage timings; leaves request_id, total_ms and earlier stages to
// the caller.
void FillPlanResponse(const PlanResult& result, const std::string& frame_id, v1::Planner planner,
                      v1::PlanGraspsResponse& response);

void ToProto(const Pose& X_FB, v1::Pose& out);
void AddStageTiming(const std::string& stage, double ms, v1::PlanGraspsResponse& response);

}  // namespace graspd::server
