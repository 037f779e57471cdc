#include "core/antipodal/antipodal_grasp_sampler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "core/antipodal/grasp_ranking.h"
#include "core/antipodal/hand_evaluator.h"
#include "core/antipodal/local_frame.h"
#include "core/mesh/point_kd_tree.h"
#include "core/mesh/surface_normals.h"
#include "core/segmentation/voxel_downsampler.h"

namespace graspd {
namespace {

// Samples evaluated between polls of the stop token (a few hundred hands).
constexpr int kSamplesPerStopCheck = 16;

bool Finite(double v) { return std::isfinite(v); }

MaybeError ValidateConfig(const AntipodalSamplerConfig& c) {
  if (c.num_samples < 1) return InvalidArgument("num_samples", "must be >= 1");
  if (c.num_orientations < 1) return InvalidArgument("num_orientations", "must be >= 1");
  if (c.num_depths < 1) return InvalidArgument("num_depths", "must be >= 1");
  if (!Finite(c.voxel_size_m) || c.voxel_size_m < 0) {
    return InvalidArgument("voxel_size_m", "must be finite and >= 0 (0 disables downsampling)");
  }
  if (!Finite(c.normal_radius_m) || c.normal_radius_m <= 0) {
    return InvalidArgument("normal_radius_m", "must be finite and > 0");
  }
  if (!Finite(c.friction_coefficient) || c.friction_coefficient < 0) {
    return InvalidArgument("friction_coefficient", "must be finite and >= 0");
  }
  if (c.min_points_in_closing_region < 1) {
    return InvalidArgument("min_points_in_closing_region", "must be >= 1");
  }
  if (!Finite(c.support_clearance_m) || c.support_clearance_m < 0) {
    return InvalidArgument("support_clearance_m", "must be finite and >= 0");
  }
  if (c.max_grasps < 1) return InvalidArgument("max_grasps", "must be >= 1");
  if (!Finite(c.palm_depth_m) || c.palm_depth_m < 0) {
    return InvalidArgument("palm_depth_m", "must be finite and >= 0");
  }
  if (!Finite(c.approach_distance_m) || c.approach_distance_m < 0) {
    return InvalidArgument("approach_distance_m", "must be finite and >= 0");
  }
  if (c.max_collision_points < 0) return InvalidArgument("max_collision_points", "must be >= 0");
  if (!Finite(c.dedupe_distance_m) || c.dedupe_distance_m < 0) {
    return InvalidArgument("dedupe_distance_m", "must be finite and >= 0");
  }
  if (!Finite(c.dedupe_angle_deg) || c.dedupe_angle_deg < 0 || c.dedupe_angle_deg > 180) {
    return InvalidArgument("dedupe_angle_deg", "must be in [0, 180]");
  }
  return std::nullopt;
}

MaybeError ValidateRequest(const AntipodalRequest& r) {
  if (r.object == nullptr) return InvalidArgument("object", "is required");
  if (!r.object->IsConsistent()) {
    return InvalidArgument("object",
                           "width * height must equal the point count, and colours "
                           "and normals must be empty or one per point");
  }
  if (r.scene != nullptr && !r.scene->IsConsistent()) {
    return InvalidArgument("scene",
                           "width * height must equal the point count, and colours "
                           "and normals must be empty or one per point");
  }
  if (r.support_plane_F) {
    if (!r.support_plane_F->normal.allFinite() || !Finite(r.support_plane_F->d)) {
      return InvalidArgument("support_plane", "must be finite");
    }
    if (r.support_plane_F->normal.norm() < 1e-9) {
      return InvalidArgument("support_plane.normal", "must not be zero");
    }
  }
  if (!r.sensor_origin_F.allFinite()) return InvalidArgument("sensor_origin", "must be finite");
  return ValidateGripper(r.gripper, "gripper");
}

SampledPoints FinitePoints(const PointCloud& cloud) {
  SampledPoints out;
  out.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (IsFinite(cloud.points[i])) out.push_back(cloud.points[i], static_cast<std::uint32_t>(i));
  }
  return out;
}

std::vector<Eigen::Vector3f> Downsampled(SampledPoints points, double voxel_size_m) {
  if (voxel_size_m <= 0) return std::move(points.points);
  return VoxelDownsample(points, static_cast<float>(voxel_size_m)).points.points;
}

// Indices 0..n-1 in a seeded order (Fisher–Yates on mt19937_64, whose output
// the standard fixes, so the order is the same on every platform).
std::vector<std::uint32_t> ShuffledIndices(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::mt19937_64 rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  return order;
}

std::string NoGraspReason(const AntipodalResult& r) {
  return "no hand passed: of " + std::to_string(r.candidates) + " evaluated, " +
         std::to_string(r.rejected_collision) + " collided, " + std::to_string(r.rejected_support) +
         " reached the support plane or came from below, " +
         std::to_string(r.rejected_too_few_points) + " held too few points, " +
         std::to_string(r.rejected_too_wide) + " needed an opening outside the gripper's stroke, " +
         std::to_string(r.rejected_not_antipodal) + " were not antipodal";
}

}  // namespace

MaybeError ValidateAntipodalSamplerConfig(const AntipodalSamplerConfig& config) {
  return ValidateConfig(config);
}

Result<AntipodalResult> SampleAntipodalGrasps(const AntipodalRequest& request,
                                              const AntipodalSamplerConfig& config,
                                              const StopToken& stop) {
  if (auto e = ValidateRequest(request)) return *e;
  if (auto e = ValidateConfig(config)) return *e;
  AntipodalResult result;
  StageClock clock(result.timings);

  // --- Object points, support side, obstacles.
  const std::vector<Eigen::Vector3f> object =
      Downsampled(FinitePoints(*request.object), config.voxel_size_m);
  if (object.size() < static_cast<std::size_t>(std::max(3, config.min_points_in_closing_region))) {
    result.reason = "the object has " + std::to_string(object.size()) +
                    " usable points, fewer than min_points_in_closing_region";
    return result;
  }
  Eigen::Vector3f lo = object[0], hi = object[0], centroid = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : object) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    centroid += p;
  }
  centroid /= static_cast<float>(object.size());
  const Eigen::Vector3f sensor = request.sensor_origin_F.cast<float>();
  const float normal_radius_m = static_cast<float>(config.normal_radius_m);
  const bool sensor_inside = (sensor.array() >= lo.array() - normal_radius_m).all() &&
                             (sensor.array() <= hi.array() + normal_radius_m).all();

  HandSearchParams params;
  const Gripper& g = request.gripper;
  params.gripper = g;
  params.palm_depth_m = config.palm_depth_m;
  params.approach_distance_m = config.approach_distance_m;
  params.widest_clear_opening = config.widest_clear_opening;
  params.num_orientations = config.num_orientations;
  // Evenly spaced up to the finger depth less a gap, so that the deepest
  // hand reaches as far as it can (a cylinder's widest chord lies a radius
  // behind the sample) without the palm touching the sample.
  const float palm_gap = std::max(0.003f, static_cast<float>(config.voxel_size_m));
  const auto finger_depth_m = static_cast<float>(g.finger_depth_m);
  for (int k = 0; k < config.num_depths; ++k) {
    const float depth =
        finger_depth_m * static_cast<float>(k + 1) / static_cast<float>(config.num_depths) -
        palm_gap;
    params.depths_m.push_back(
        std::max(depth, 0.5f * finger_depth_m / static_cast<float>(config.num_depths)));
  }
  params.min_points = config.min_points_in_closing_region;
  params.max_collision_points = config.max_collision_points;
  params.cos_friction_cone = static_cast<float>(std::cos(std::atan(config.friction_coefficient)));
  params.contact_band_m = std::max(0.003f, 1.5f * static_cast<float>(config.voxel_size_m));
  params.clearance_m = static_cast<float>(config.support_clearance_m);
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  if (request.support_plane_F) {
    const double norm = request.support_plane_F->normal.norm();
    Eigen::Vector3f n = (request.support_plane_F->normal / norm).cast<float>();
    float d = static_cast<float>(request.support_plane_F->d / norm);
    // "Up" is the side of the plane the object stands on.
    if (n.dot(centroid) + d < 0) {
      n = -n;
      d = -d;
    }
    params.plane_normal = n;
    params.plane_offset_m = d;
    params.down = -n;
    up = n;
  } else if (!sensor_inside && (sensor - centroid).norm() > 1e-6f) {
    up = (sensor - centroid).normalized();
  }
  if (!sensor_inside) params.sensor_position = sensor;

  const PointKdTree object_tree(object);
  // Obstacles: scene points near enough to touch a hand, not on the object,
  // and not below the clearance band (the plane test already excludes any
  // box that could hold those).
  std::vector<Eigen::Vector3f> obstacles;
  if (request.scene != nullptr) {
    const float reach = HandEvaluator::GatherRadius(params);
    const Eigen::Vector3f box_lo = lo.array() - reach, box_hi = hi.array() + reach;
    SampledPoints near;
    for (std::size_t i = 0; i < request.scene->size(); ++i) {
      const Eigen::Vector3f& p = request.scene->points[i];
      if (!IsFinite(p) || (p.array() < box_lo.array()).any() ||
          (p.array() > box_hi.array()).any()) {
        continue;
      }
      if (params.plane_normal &&
          params.plane_normal->dot(p) + params.plane_offset_m < params.clearance_m) {
        continue;
      }
      near.push_back(p, static_cast<std::uint32_t>(i));
    }
    const float same_surface = std::max(0.002f, static_cast<float>(config.voxel_size_m));
    for (const Eigen::Vector3f& p : Downsampled(std::move(near), config.voxel_size_m)) {
      if (!object_tree.AnyWithin(p, same_surface)) obstacles.push_back(p);
    }
  }
  std::unique_ptr<PointKdTree> obstacle_tree;
  if (!obstacles.empty()) obstacle_tree = std::make_unique<PointKdTree>(obstacles);
  clock.Lap("prepare");
  if (auto e = stop.Check("normals")) return *e;

  // --- Normals.
  NormalOrientation orientation;
  orientation.reference = sensor_inside ? centroid : sensor;
  orientation.away_from_reference = sensor_inside;
  // Computed on first use: only near the samples and at the contacts.
  LazySurfaceNormals normals(object_tree, object, config.normal_radius_m, orientation);
  clock.Lap("normals");
  if (auto e = stop.Check("sampling")) return *e;

  // --- Samples: the first num_samples points, in seeded order, with a normal.
  const std::vector<std::uint32_t> order = ShuffledIndices(object.size(), config.seed);
  std::vector<std::uint32_t> samples;
  samples.reserve(std::min(order.size(), static_cast<std::size_t>(config.num_samples)));
  for (std::uint32_t i : order) {
    if (samples.size() >= static_cast<std::size_t>(config.num_samples)) break;
    if (HasNormal(normals[i])) samples.push_back(i);
  }
  clock.Lap("sampling");

  // --- Hands.
  HandEvaluator evaluator(params, object, normals, object_tree,
                          obstacle_tree ? &obstacles : nullptr, obstacle_tree.get());
  std::vector<HandCandidate> passed;
  HandCounters counters;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i % kSamplesPerStopCheck == 0) {
      if (auto e = stop.Check("evaluation")) return *e;
    }
    const std::uint32_t s = samples[i];
    const std::optional<LocalSurfaceFrame> frame =
        EstimateLocalFrame(object_tree, normals, object[s], normals[s], normal_radius_m);
    if (frame) evaluator.EvaluateSample(s, *frame, &passed, &counters);
  }
  result.candidates = counters.candidates;
  result.rejected_collision = counters.collision;
  result.rejected_support = counters.support;
  result.rejected_too_few_points = counters.too_few;
  result.rejected_not_antipodal = counters.not_antipodal;
  result.rejected_too_wide = counters.too_wide;
  clock.Lap("evaluation");
  if (auto e = stop.Check("ranking")) return *e;

  // --- Ranking.
  const std::vector<std::size_t> kept =
      RankAndDeduplicate(passed, static_cast<float>(config.dedupe_distance_m),
                         static_cast<float>(config.dedupe_angle_deg), config.max_grasps);
  const float cos_top = std::cos(std::numbers::pi_v<float> / 4);
  for (std::size_t k : kept) {
    const HandCandidate& c = passed[k];
    Grasp grasp;
    grasp.X_FG.linear() = c.R_FG.cast<double>();
    grasp.X_FG.translation() = c.p_FG.cast<double>();
    grasp.opening_m = c.opening_m;
    grasp.force_n = g.max_force_n;
    grasp.score = c.score;
    grasp.approach = c.R_FG.col(2).dot(-up) >= cos_top ? ApproachKind::kTop : ApproachKind::kSide;
    grasp.object_id = request.object_id;
    grasp.planner = "antipodal";
    result.grasps.push_back(std::move(grasp));
  }
  if (result.grasps.empty()) {
    result.reason = samples.empty() ? "no object point has a surface normal (too sparse for "
                                      "normal_radius_m)"
                                    : NoGraspReason(result);
  }
  clock.Lap("ranking");
  return result;
}

}  // namespace graspd
