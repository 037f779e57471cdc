#pragma once
// Pipeline A (docs/architecture.md, Pipeline A): crop to the workspace, voxel-downsample, find
// the support plane by RANSAC, cluster what stands on it into objects, fit a
// collision box per object and apply the box grasp rule (TabletopPlanner), or
// sample antipodal grasps on each object's points instead
// (PlanTabletopAntipodal). One call is self-contained; a TabletopPlanner is
// immutable after construction and safe to share between threads.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"
#include "core/completion/support_extrusion.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"
#include "core/grasp/plan_result.h"

namespace graspd {

// Defaults suit a tabletop seen by an RGB-D or stereo camera 0.5–2 m away.
struct TabletopPlannerConfig {
  double voxel_size_m = 0.005;        // 0 disables downsampling
  double plane_distance_m = 0.01;     // RANSAC inlier threshold
  int plane_iterations = 200;         // RANSAC hypotheses
  double plane_max_tilt_deg = 20.0;   // with a gravity axis: max normal tilt from it
  double cluster_tolerance_m = 0.02;  // Euclidean clustering distance
  int min_cluster_points = 40;        // after downsampling
  int max_cluster_points = 200000;
  double min_object_height_m = 0.015;  // top of an object above the plane
  double max_object_height_m = 0.6;    // taller clusters are not tabletop objects
  double object_clearance_m = 0.012;   // points closer to the plane belong to it
  double box_margin_m = 0.0;           // added on every side of the collision box
  std::uint64_t seed = 42;             // RANSAC; fixed for reproducible answers
};

struct TabletopRequest {
  std::optional<AxisAlignedBox> workspace;  // in the cloud frame; none = all
  Gripper gripper;
  std::optional<Eigen::Vector3d> gravity_F;  // unit direction of gravity, if known
  Eigen::Vector3d sensor_origin_F = Eigen::Vector3d::Zero();
  std::optional<std::uint32_t> target_object_id;  // grasps only for this object
  std::optional<ImageBox> target_image_box;       // organized clouds: objects in this box
  std::size_t max_grasps = 16;
  std::size_t max_objects = 64;
  bool keep_object_points = false;  // fill PlanResult::object_points (other planners use them)
};

class TabletopPlanner {
 public:
  explicit TabletopPlanner(TabletopPlannerConfig config = {});

  // Errors: INVALID_ARGUMENT for an inconsistent cloud or an invalid gripper or
  // workspace (naming the field); DEADLINE_EXCEEDED / CANCELLED when `stop`
  // fires between stages. An empty scene or no plane is OK with a reason.
  Result<PlanResult> Plan(const PointCloud& cloud, const TabletopRequest& request,
                          const StopToken& stop = {}) const;

  const TabletopPlannerConfig& config() const { return config_; }

 private:
  TabletopPlannerConfig config_;
};

// The same segmentation, then antipodal grasps on each object's points with
// every object (its own points included) as an obstacle; ranked together and
// capped at request.max_grasps. Errors as TabletopPlanner::Plan's and the
// sampler's. Precondition: `config` valid.
Result<PlanResult> PlanTabletopAntipodal(const PointCloud& cloud, const TabletopRequest& request,
                                         const TabletopPlannerConfig& config,
                                         const AntipodalSamplerConfig& antipodal,
                                         const StopToken& stop = {});

struct TabletopAutoConfig {
  SupportExtrusionConfig completion;  // each object's hidden surface
  // The hand's path from its pre-grasp, checked clear of every object's observed and hypothesised
  // surface: graspd-sim-bench's pre-grasp standoff (robot_bridge's default is 0.08 m).
  double approach_distance_m = 0.05;
  // Open the full stroke where that hand is clear: a single view underestimates how wide an
  // object is on its hidden side (a lying can's far silhouette is above its equator).
  bool widest_clear_opening = true;
};

// Pipeline A's `auto`: as PlanTabletopAntipodal, but every object's observed points are completed
// first with the surface one view cannot see, extruded to the support plane and carved by what the
// view saw as empty (core/completion/support_extrusion.h): the antipodal test then finds the faces
// opposite the visible ones, and the hidden parts of the neighbours are obstacles, not free space.
// The carving takes the cloud as one view from request.sensor_origin_F; on a cloud fused from
// several views it can only drop hypotheses (points seen from elsewhere read as seen-through), so
// the answer tends to PlanTabletopAntipodal's. Without a support plane it is PlanTabletopAntipodal
// with the approach path checked.
Result<PlanResult> PlanTabletopAuto(const PointCloud& cloud, const TabletopRequest& request,
                                    const TabletopPlannerConfig& config,
                                    const AntipodalSamplerConfig& antipodal,
                                    const TabletopAutoConfig& auto_config = {},
                                    const StopToken& stop = {});

// INVALID_ARGUMENT naming the member for a config no planner can run with.
MaybeError ValidateTabletopConfig(const TabletopPlannerConfig& config);

}  // namespace graspd
