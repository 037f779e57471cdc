#pragma once
// Evaluates the parallel-jaw hand hypotheses at one sampled surface point for
// the antipodal sampler: each rotation of the closing axis about the surface
// normal, each approach depth. Geometry, in the grasp frame G of
// core/grasp/grasp.h (+z approach into the object, +x closing, origin midway
// between the fingertips):
//   fingers   z in [-finger_depth, 0], |y| <= finger_width / 2, the inner faces
//             at x = xc -/+ opening / 2, thickness along x;
//   closing   between the inner faces over the fingers' depth and width;
//   palm      z in [-finger_depth - palm_depth, -finger_depth), spanning both
//             fingers.
// The fingers close on the object points found between fully opened fingers
// (centred on the sample): the opening is their extent along x plus the
// margin (or, with `widest_clear_opening`, the full stroke when that hand is clear), and the
// hand is shifted along x to centre them (xc). A hand is kept
// when those points are at least `min_points`, the opening fits the stroke,
// every box is `clearance_m` above the support plane, no more than
// `max_collision_points` scene or object points lie in the fingers and palm (swept
// back along the approach by `approach_distance_m`: the path from the pre-grasp) or
// scene points between the fingers, and at each jaw at least half the contact
// points (within `contact_band_m` of the extreme along x) have normals within
// the friction cone of the closing axis. Units: metres; every point and
// direction in the cloud frame F. Computes in float (the gripper's doubles are
// converted once, at construction). Not thread-safe (reuses buffers): one per thread.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/antipodal/local_frame.h"
#include "core/grasp/gripper.h"
#include "core/mesh/point_kd_tree.h"
#include "core/mesh/surface_normals.h"

namespace graspd {

struct HandSearchParams {
  Gripper gripper;            // fingers, stroke and opening margin (validated by the caller)
  double palm_depth_m = 0.0;  // the sampler's palm box behind the fingers, along the approach
  double approach_distance_m = 0.0;   // the path from the pre-grasp: fingers and palm swept back
  bool widest_clear_opening = false;  // open the full stroke when that is clear, else the narrowest
  int num_orientations = 8;           // over [0, pi)
  std::vector<float> depths_m;        // fingertip offsets past the sample along the approach
  int min_points = 10;
  int max_collision_points = 0;
  float cos_friction_cone = 0.9f;
  float contact_band_m = 0.003f;
  // Support plane n·p + d >= clearance_m for every box; n (unit, frame F)
  // points to the object's side.
  std::optional<Eigen::Vector3f> plane_normal;
  float plane_offset_m = 0, clearance_m = 0;
  std::optional<Eigen::Vector3f> down;             // for the approach score (top-down), frame F
  std::optional<Eigen::Vector3f> sensor_position;  // for the approach score (line of sight), F
};

struct HandCandidate {
  Eigen::Matrix3f R_FG;  // columns: closing x, y, approach z
  Eigen::Vector3f p_FG;  // origin midway between the fingertips
  float opening_m = 0;   // margin included
  float score = 0;       // in [0, 1]
};

struct HandCounters {
  std::size_t candidates = 0, collision = 0, support = 0, too_few = 0, not_antipodal = 0,
              too_wide = 0;
};

class HandEvaluator {
 public:
  // The referenced objects must outlive the evaluator. `object_normals` is
  // indexed like `object_points`; `obstacle_tree` may be null (no obstacles).
  HandEvaluator(HandSearchParams params, const std::vector<Eigen::Vector3f>& object_points,
                LazySurfaceNormals& object_normals, const PointKdTree& object_tree,
                const std::vector<Eigen::Vector3f>* obstacle_points,
                const PointKdTree* obstacle_tree);

  // Appends the hands that pass at object point `sample` with local frame
  // `frame`; counts every hypothesis in `counters`.
  void EvaluateSample(std::uint32_t sample, const LocalSurfaceFrame& frame,
                      std::vector<HandCandidate>* out, HandCounters* counters);

  // Radius around a sample that holds every box of every hypothesis.
  static float GatherRadius(const HandSearchParams& params);

 private:
  struct LocalPoint {
    float u, v, w;  // along binormal, curvature axis, approach; from the sample
    std::uint32_t index;
    bool is_object;
  };
  struct SlabPoint {
    float x, y, w;
    std::uint32_t index;
    bool is_object;
  };
  struct Axes {
    Eigen::Vector3f x, y, z;
  };
  // The gripper and palm as the inner loops use them: float, converted once.
  struct Hand {
    float max_opening_m, min_opening_m, opening_margin_m;
    float finger_depth_m, finger_width_m, finger_thickness_m, palm_depth_m;
    float approach_distance_m;
  };

  enum class HandRejection { kNone, kSupport, kCollision };

  void EvaluateHand(const Eigen::Vector3f& sample, const Axes& axes, float depth,
                    std::vector<HandCandidate>* out, HandCounters* counters);
  // The hand at `origin` with `opening` (centred at x_centre): above the support, and clear of
  // every point but the held ones (x in [x_min, x_max]) between the fingers.
  HandRejection CheckClear(const Eigen::Vector3f& origin, const Axes& axes, float depth,
                           float x_centre, float opening, float x_min, float x_max) const;
  bool BoxAboveSupport(const Eigen::Vector3f& origin, const Axes& axes,
                       const Eigen::Vector3f& centre_G, const Eigen::Vector3f& half_G) const;
  float ApproachScore(const Eigen::Vector3f& origin, const Eigen::Vector3f& approach) const;

  HandSearchParams params_;
  Hand hand_;
  const std::vector<Eigen::Vector3f>& object_points_;
  LazySurfaceNormals& object_normals_;
  const PointKdTree& object_tree_;
  const std::vector<Eigen::Vector3f>* obstacle_points_;
  const PointKdTree* obstacle_tree_;
  float gather_radius_ = 0;
  std::vector<LocalPoint> local_;
  std::vector<SlabPoint> slab_;
  std::vector<std::uint32_t> held_;  // slab entries between the fully opened fingers
};

}  // namespace graspd
