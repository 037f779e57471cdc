#pragma once
// Pipeline D end to end (docs/architecture.md, Pipeline D): sparse reconstruction (or a given
// cloud) → RANSAC ground plane → kNN outlier removal → the object (what stands
// above the plane) → a virtual depth camera rendering the object from several
// orientations (top-down and 45° around it; PhoXi intrinsics by default) →
// hole inpainting → a depth planner in each view (pipeline C's; antipodal
// sampling on the cloud when none is given) → grasps back to W, any reaching
// below the ground plane rejected → the best of each view and overall.
// World frame W, metres. Thread-safe if the planner is.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/capture/multi_view_planner.h"
#include "core/capture/sfm/capture_types.h"
#include "core/capture/sfm/sparse_reconstruction.h"
#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd {

struct CaptureCleaningOptions {
  int knn_k = 10;                           // neighbours of the outlier test
  double knn_epsilon_m = 0.005;             // drop when the mean distance to them exceeds this
  double plane_distance_m = 0.005;          // RANSAC ground-plane inlier distance
  double min_height_above_plane_m = 0.003;  // object = points higher than this above the plane
};

struct CaptureOptions {
  SparseReconstructionOptions sfm;
  CaptureCleaningOptions cleaning;
  VirtualViewOptions views;
};

struct CaptureInput {
  std::string frame_id;  // W
  CaptureCameraModel camera;
  std::vector<CaptureFrame> frames;  // frames, or …
  // … an already reconstructed cloud (then frames is empty, or its frames'
  // poses only locate the capture's focus, see ground_object_extractor.h).
  std::optional<PointCloud> cloud_W;
  std::optional<Eigen::Vector3d> up_W;  // against gravity, when known
  Gripper gripper;
};

struct CaptureResult {
  std::size_t sparse_points = 0;
  std::size_t outliers_removed = 0;
  PointCloud object_W;  // cleaned, unorganized
  Plane ground_W;       // normal = up
  std::size_t ground_inliers = 0;
  OrientedBox object_box_W;
  std::vector<CaptureViewGrasps> views;
  std::vector<Grasp> grasps_W;  // the best of each view, best first
  std::size_t frames_used = 0;
  std::vector<std::string> warnings;
  // "sfm.<stage>" (ReconstructSparse's), "plane", "outliers", "object", "box",
  // "render", "inpaint", "plan" (the last three summed over the views).
  std::vector<StageTiming> timings;
  std::string reason;  // why no grasps / no object, when none
};

// Errors as ReconstructSparse's, plus INVALID_ARGUMENT naming "cloud" (empty
// or no finite point) and "gripper.<member>". A capture with no ground plane
// or nothing standing on it (a blank wall) is OK with no grasps and a reason.
// `planner` may be null (antipodal sampling on the object cloud instead).
// Everything after the cloud is PlanCaptureCloud.
Result<CaptureResult> ReconstructCapture(const CaptureInput& input, const CaptureOptions& options,
                                         const DepthGraspPlanner* planner,
                                         const StopToken& stop = {});

// What pipeline D plans on once it has a cloud in W.
struct CaptureCloudInput {
  std::string frame_id;  // W
  // The cameras the cloud was seen from (may be empty): they say which side of
  // the ground is up when up_W is not given, and locate the capture's focus
  // (ground_object_extractor.h); with fewer than two the object is the largest
  // cluster standing on the ground.
  std::vector<Pose> X_WC;
  std::optional<Eigen::Vector3d> up_W;        // against gravity, when known
  std::optional<AxisAlignedBox> workspace_W;  // points outside are ignored; none = all
  Gripper gripper;
};

// Pipeline D from a cloud in W (the stages after structure from motion, shared
// by ReconstructCapture and PlanGrasps' PLANNER_MULTI_VIEW): the finite points
// inside the workspace → RANSAC ground plane → kNN outlier removal → the
// object → its box standing on the ground → PlanMultiView. Fills every member
// of CaptureResult but frames_used and warnings; sparse_points = the points
// planned on; timings "plane", "outliers", "object", "box", "render",
// "inpaint", "plan". Errors: INVALID_ARGUMENT naming "gripper.<member>",
// "up_W", "cleaning.<member>" or "views.<member>"; the planner's;
// DEADLINE_EXCEEDED / CANCELLED from `stop` between stages. No finite point
// (in the workspace), no ground plane or nothing standing on it is OK with no
// grasps and a reason. `planner` may be null (antipodal sampling instead).
Result<CaptureResult> PlanCaptureCloud(const PointCloud& cloud_W, const CaptureCloudInput& input,
                                       const CaptureOptions& options,
                                       const DepthGraspPlanner* planner,
                                       const StopToken& stop = {});

}  // namespace graspd
