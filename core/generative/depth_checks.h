#pragma once
// Validation shared by the depth-image planners (the errors documented on
// DepthGraspPlanner::Plan). Thread-safe.

#include <vector>

#include "core/common/result.h"
#include "core/generative/depth_grasp_planner.h"

namespace graspd {

// Plausible depth: the median of the valid (finite, > 0) pixels must lie in
// [kMinMedianDepthM, kMaxMedianDepthM]; above it the image is most likely
// millimetres declared as metres.
inline constexpr double kMinMedianDepthM = 0.02;
inline constexpr double kMaxMedianDepthM = 20.0;

// The median of the valid (finite, > 0) depths, sampling every 3rd pixel (all
// of them when that finds none); NaN when there are none.
double MedianValidDepth(const std::vector<float>& depth_m);

// INVALID_ARGUMENT naming "rgbd.depth", "rgbd.color", "rgbd.intrinsics.<member>",
// "target.image_box", "crop_size_px" or "gripper.<member>"; std::nullopt when the
// request can be planned on. `needs_colour`: the planner requires request.color.
MaybeError ValidateDepthPlanRequest(const DepthPlanRequest& request, bool needs_colour);

}  // namespace graspd
