#pragma once
// Multi-view grasp planning on a cleaned capture (docs/architecture.md, Pipeline D): the object
// cloud is rendered by the virtual depth camera from each virtual view
// (virtual_views.h) over the ground plane, holes inpainted, and planned by a
// depth planner (target box = the object's pixels, 4 px grown, crop_to_target: the
// input is the square around it); grasps go
// back to W (X_WG = X_WC · X_CG) and any whose gripper reaches below the
// ground plane is rejected. Without a planner the antipodal sampler runs on
// the object cloud instead (one view "antipodal"), with the same rule.
// Thread-safe if the planner is.
//
// The gripper, in the grasp frame G (core/grasp/grasp.h; as the antipodal
// sampler's hand): two fingers, inner faces at x = ±opening/2, each
// finger_thickness_m thick outwards along x, finger_width_m wide along y,
// spanning z in [-finger_depth_m, 0] (the fingertips at z = 0). It reaches
// below the plane when any corner of either finger is more than
// `tolerance_m` below it.

#include <optional>
#include <string>
#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd {

struct VirtualViewOptions {
  int view_count = 9;  // 1 top-down + (view_count - 1) at 45° around it
  double tilt_deg = 45.0;
  PinholeIntrinsics intrinsics{1032, 772, 1122.0, 1122.0, 511.5, 384.0};  // PhoXi M
  double distance_margin = 1.5;  // camera distance = margin x the distance that fits the object
  int max_grasps_per_view = 4;
  // Added with the implementation:
  int splat_radius_px = -1;  // half-side of each point's square; -1 = from the point spacing
  int close_radius_px = -1;  // silhouette closing (holes to inpaint); -1 = from the spacing
  std::size_t planner_candidates = 16;   // grasps asked of the planner per view
  double below_plane_tolerance_m = 0.0;  // a gripper corner this far below the plane still passes
};

struct CaptureViewGrasps {
  std::string view;              // "top", "side_000", "side_045", ...
  Pose X_WC = Pose::Identity();  // the virtual camera (OpenCV axes)
  std::size_t candidates = 0;
  std::size_t rejected_below_plane = 0;
  std::vector<Grasp> grasps_W;  // kept, best first
  std::string reason;
  double render_ms = 0, inpaint_ms = 0, plan_ms = 0;  // this view's stages
  std::size_t hole_pixels = 0;                        // inpainted
};

bool GripperReachesBelowPlane(const Grasp& grasp_W, const Gripper& gripper, const Plane& ground_W,
                              double tolerance_m = 0.0);

struct MultiViewPlan {
  std::vector<CaptureViewGrasps> views;
  std::vector<Grasp> grasps_W;       // the best of each view, best first
  std::vector<StageTiming> timings;  // render, inpaint, plan (summed over the views)
  std::string reason;                // why there are none, when there are none
};

// object_W: the object's points (finite); box_W: its box (views look at the
// centre; the distance fits the box's circumscribed sphere). Errors: the
// planner's (DEADLINE_EXCEEDED / CANCELLED from `stop` between views);
// INVALID_ARGUMENT from the antipodal sampler. A view whose planner call
// fails with another error keeps that error as its reason.
Result<MultiViewPlan> PlanMultiView(const PointCloud& object_W, const Plane& ground_W,
                                    const OrientedBox& box_W, const Gripper& gripper,
                                    const DepthGraspPlanner* planner,
                                    const VirtualViewOptions& options, const StopToken& stop = {});

}  // namespace graspd
