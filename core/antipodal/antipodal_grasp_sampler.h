#pragma once
// Antipodal grasp sampling (the GPD / agile_grasp family; DESIGN.md §1 B):
// estimate surface normals, sample surface points of the object, build a
// local frame at each (normal, principal curvature axis), try several hand
// orientations about the normal and several approach depths, reject hands
// whose fingers or palm collide with the scene or reach through the support
// plane, or that hold too few points between the fingers, keep those whose
// contacts on both jaws are antipodal within the friction cone, then score
// and rank. Frames: everything in the cloud frame F; grasp frames follow
// core/grasp/grasp.h. Deterministic for a given seed. Thread-safe.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd {

struct AntipodalSamplerConfig {
  int num_samples = 200;        // surface points tried as grasp centres
  int num_orientations = 8;     // hand rotations about the surface normal, over [0°, 180°)
  int num_depths = 3;           // approach depths per orientation
  double voxel_size_m = 0.003;  // object and scene downsampled first; 0 = off
  double normal_radius_m = 0.01;
  double friction_coefficient = 0.5;  // friction cone half-angle = atan(mu)
  int min_points_in_closing_region = 10;
  double support_clearance_m = 0.005;  // fingers must stay this far above the plane
  std::size_t max_grasps = 32;         // after ranking
  std::uint64_t seed = 7;
  // Refinements beyond the first sketch of this header:
  double palm_depth_m = 0.02;       // palm box behind the fingers, along the approach
  int max_collision_points = 0;     // points tolerated in finger and palm boxes (sensor noise)
  double dedupe_distance_m = 0.01;  // grasps closer than this ...
  double dedupe_angle_deg = 15.0;   // ... and within this rotation are duplicates
};

struct AntipodalRequest {
  const PointCloud* object = nullptr;  // the object's points, frame F; required
  const PointCloud* scene = nullptr;   // obstacles (may include the object); null = object only
  std::optional<Plane> support_plane_F;
  Gripper gripper;
  Eigen::Vector3d sensor_origin_F = Eigen::Vector3d::Zero();  // approaches favour facing it
  std::uint32_t object_id = 0;                                // copied into each grasp
};

struct AntipodalResult {
  std::vector<Grasp> grasps;   // ranked, best first; planner = "antipodal"
  std::size_t candidates = 0;  // hands evaluated
  std::size_t rejected_collision = 0;
  std::size_t rejected_support = 0;
  std::size_t rejected_too_few_points = 0;
  std::size_t rejected_not_antipodal = 0;
  std::size_t rejected_too_wide = 0;
  std::vector<StageTiming> timings;  // normals, sampling, evaluation, ranking
  std::string reason;                // why there are no grasps, when there are none
};

// INVALID_ARGUMENT naming "object" / "gripper.<member>" / the config member
// for a missing or inconsistent cloud, an invalid gripper or config.
// DEADLINE_EXCEEDED / CANCELLED when `stop` fires. Too few object points is OK
// with no grasps and a reason.
Result<AntipodalResult> SampleAntipodalGrasps(const AntipodalRequest& request,
                                              const AntipodalSamplerConfig& config,
                                              const StopToken& stop = {});

}  // namespace graspd
