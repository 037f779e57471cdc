#pragma once
// Antipodal grasp sampling (the GPD / agile_grasp family; docs/architecture.md, Pipeline B):
// estimate surface normals, sample surface points of the object, build a
// local frame at each (normal, principal curvature axis), try several hand
// orientations about the normal and several approach depths, reject hands
// whose fingers or palm collide with the scene or reach through the support
// plane, or that hold too few points between the fingers, keep those whose
// contacts on both jaws are antipodal within the friction cone, then score
// and rank. Frames: everything in the cloud frame F; grasp frames follow
// core/grasp/grasp.h. Deterministic for a given seed. Thread-safe.
//
// The hand, in the grasp frame G (+z approach into the object, +x closing):
// the origin is midway between the fingertips, i.e. at the fingers' far end
// along the approach; the fingers span z in [-finger_depth_m, 0], the palm
// z in [-finger_depth_m - palm_depth_m, -finger_depth_m); the inner finger
// faces sit at x = ±opening_m / 2, each finger finger_thickness_m thick along
// x and finger_width_m wide along y. The opening is the extent along x of the
// object points between the fully opened fingers plus the gripper's
// opening_margin_m, and the hand is centred on them along x.
//
// Steps and choices:
// - object and scene are voxel-downsampled (voxel_size_m); non-finite points
//   are skipped; scene points farther from the object than a hand reaches,
//   within one voxel (at least 2 mm) of an object point (the object itself),
//   or below the support clearance band are dropped (the plane test covers
//   those);
// - normals: PCA over normal_radius_m, signed towards sensor_origin_F, or away
//   from the object's centroid when the sensor lies inside the object's
//   bounds (a complete model centred on the origin, like GPD's krylon.pcd);
//   computed on first use (near the samples and at the contacts only), so
//   their cost shows in the sampling and evaluation timings;
// - at each sample, approach = -normal; orientations k·180°/num_orientations
//   about it, starting with the closing axis across the curvature axis;
//   fingertip depths past the sample: finger_depth·k/num_depths less a 3 mm
//   (or one voxel) gap before the palm;
// - "up" is the support plane's normal on the object's side; without a plane,
//   the direction from the object towards the sensor (when outside), else +z
//   of F. An approach may point up by at most 10° (none come from below);
//   every finger and palm box stays support_clearance_m above the plane;
// - no more than max_collision_points points in the fingers and palm, and no
//   scene (non-object) points between the fingers;
// - antipodal: at each jaw, at least half of the object points within 3 mm (or
//   1.5 voxels) of the extreme along x have normals within atan(mu) of the
//   closing axis. Normal signs are not used there (silhouette normals are
//   ambiguous); the jaw's side follows from the extreme;
// - score in [0, 1] = 0.35 antipodality (mean |n·x| of the contacts, the worse
//   jaw) + 0.25 finger depth on the object + 0.1 centring across the finger
//   width + 0.3 approach alignment (the better of top-down against "up" and
//   along the line of sight from the sensor);
// - ranked best first (ties in sampling order), near duplicates dropped
//   (dedupe_*), at most max_grasps. approach = kTop when the approach is
//   within 45° of -up, else kSide. force_n = gripper.max_force_n.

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
  double palm_depth_m = 0.02;         // palm box behind the fingers, along the approach
  double approach_distance_m = 0.0;   // fingers and palm must also be clear this far back (the
                                      // path from a pre-grasp); 0 = the final pose only
  bool widest_clear_opening = false;  // open the full stroke where clear (room for what one view
                                      // hides of the width), else extent + opening margin
  int max_collision_points = 0;       // points tolerated in finger and palm boxes (sensor noise)
  double dedupe_distance_m = 0.01;    // grasps closer than this ...
  double dedupe_angle_deg = 15.0;     // ... and within this rotation are duplicates
};

// INVALID_ARGUMENT naming the member ("num_samples", unprefixed) for a count
// < 1 (max_collision_points < 0), a non-finite or negative length, a
// non-positive normal_radius_m or a dedupe_angle_deg outside [0, 180].
MaybeError ValidateAntipodalSamplerConfig(const AntipodalSamplerConfig& config);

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
  std::vector<StageTiming> timings;  // prepare, normals, sampling, evaluation, ranking
  std::string reason;                // why there are no grasps, when there are none
};

// INVALID_ARGUMENT naming "object" / "scene" / "support_plane" /
// "sensor_origin" / "gripper.<member>" / the config member for a missing or
// inconsistent cloud, a non-finite or zero plane, an invalid gripper or
// config. DEADLINE_EXCEEDED / CANCELLED (from `stop`, polled between stages
// and every 16 samples, i.e. every few hundred hands) when `stop` fires. Too
// few object points, or no hand passing, is OK with no grasps and a reason.
// Cost: O(samples · orientations · points within a hand's reach of a sample).
Result<AntipodalResult> SampleAntipodalGrasps(const AntipodalRequest& request,
                                              const AntipodalSamplerConfig& config,
                                              const StopToken& stop = {});

}  // namespace graspd
