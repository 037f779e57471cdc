#pragma once
// Turns graspctl's plan arguments into a PlanGraspsRequest, loading the scene:
// --cloud sends the file's bytes (or, with --packed, the decoded cloud as
// PackedPointCloud), --example the synthetic tabletop as PackedPointCloud,
// --scene only the name. The cloud is also kept locally for --png/--ply.

#include <optional>

#include "client/graspctl/plan_options.h"
#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/io/packed_cloud.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "proto/convert/packed_cloud_conversion.h"

namespace graspd::graspctl {

struct LoadedPlan {
  graspd::v1::PlanGraspsRequest request;
  std::optional<PointCloud> cloud;  // what was sent, decoded; none for --scene
};

// INVALID_ARGUMENT naming the file for an unreadable or malformed cloud
// (malformed only detected here when the cloud must be decoded locally).
// decode_locally: also parse --cloud files (needed for --png/--ply/--packed).
Result<LoadedPlan> LoadPlan(const PlanArgs& args, bool decode_locally);

// PlanArgs' options (planner, ROI, gripper, gravity, limits) onto `request`.
void ApplyPlanOptions(const PlanArgs& args, graspd::v1::PlanGraspsRequest& request);

}  // namespace graspd::graspctl
