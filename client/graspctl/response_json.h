#pragma once
// The PlanGraspsResponse in protobuf's JSON mapping with the proto's own field
// names and every field printed (so empty lists and zero values still appear).

#include <string>

#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::graspctl {

std::string ResponseToJson(const graspd::v1::PlanGraspsResponse& response);

// A few lines for people: objects with boxes, grasps, the plane, timings.
std::string ResponseSummary(const graspd::v1::PlanGraspsResponse& response);

}  // namespace graspd::graspctl
