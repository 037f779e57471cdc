#pragma once
// The planner of graspd-sim-bench: graspd's PlanGrasps over gRPC, called exactly as a client with
// a calibrated camera calls it.
//   input cloud  the frame as an organized XYZRGB cloud in the world (table) frame W, with the
//                workspace box over the table, gravity -z_W and the camera's position as the
//                sensor origin — what a cell that knows its camera pose sends;
//   input rgbd   float depth + RGB + intrinsics in the camera frame C, gravity and a workspace box
//                expressed in C (the box's axis-aligned hull there).
// The top-ranked grasp (the service ranks them) comes back in W. Thread-compatible: one per thread.

#include <string>

#include "client/graspd_client.h"
#include "core/grasp/gripper.h"
#include "sim/protocol/clutter_removal.h"

namespace graspd::sim {

enum class BenchInput { kCloud, kRgbd };

struct ServicePlannerConfig {
  graspd::v1::Planner planner = graspd::v1::PLANNER_AUTO;
  BenchInput input = BenchInput::kCloud;
  Gripper gripper;
  // The workspace over the table in W: the pile's square plus a margin, up to 40 cm.
  Eigen::Vector3d workspace_min_W{-0.25, -0.25, -0.02};
  Eigen::Vector3d workspace_max_W{0.25, 0.25, 0.40};
  int deadline_ms = 60'000;
};

// The request for one frame (exposed for tests).
graspd::v1::PlanGraspsRequest BuildPlanRequest(const ServicePlannerConfig& config,
                                               const PlannerInput& in);

// The top grasp of a response in W; has_grasp false with the response's reason when none.
PlannerAnswer AnswerFromResponse(const ServicePlannerConfig& config, const PlannerInput& in,
                                 const graspd::v1::PlanGraspsResponse& response);

// A GraspPlannerFn that calls `client`; a failed call is an answer with error = true and the
// status in `reason`. `client` must outlive the function.
GraspPlannerFn MakeServicePlanner(client::GraspdClient& client, ServicePlannerConfig config);

}  // namespace graspd::sim
