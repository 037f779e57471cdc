#include "core/pipelines/tabletop/tabletop_pipeline.h"

#include <algorithm>
#include <cmath>

#include "core/grasp/box_grasp_rule.h"
#include "core/grasp/rank_grasps.h"
#include "core/planning/organized_projection.h"
#include "core/planning/support_footprint.h"
#include "core/segmentation/euclidean_clusterer.h"
#include "core/segmentation/oriented_box_fitter.h"
#include "core/segmentation/support_plane_estimator.h"
#include "core/segmentation/voxel_downsampler.h"
#include "core/segmentation/workspace_crop.h"

namespace graspd {
namespace {

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

MaybeError ValidateRequest(const PointCloud& cloud, const TabletopRequest& req) {
  if (!cloud.IsConsistent()) {
    return InvalidArgument("cloud",
                           "width * height must equal the number of points, and "
                           "colours/normals must match it");
  }
  if (auto e = ValidateGripper(req.gripper, "gripper")) return e;
  if (req.workspace) {
    if (!AllFinite(req.workspace->min_m) || !AllFinite(req.workspace->max_m)) {
      return InvalidArgument("workspace", "bounds must be finite");
    }
    if ((req.workspace->min_m.array() > req.workspace->max_m.array()).any()) {
      return InvalidArgument("workspace", "min_m must not exceed max_m on any axis");
    }
  }
  if (req.gravity_F) {
    if (!AllFinite(*req.gravity_F)) return InvalidArgument("gravity", "must be finite");
    if (req.gravity_F->norm() < 1e-9) return InvalidArgument("gravity", "must not be zero");
  }
  if (!AllFinite(req.sensor_origin_F)) return InvalidArgument("sensor_origin", "must be finite");
  return std::nullopt;
}

std::optional<ImageBox> PixelBounds(const std::vector<std::uint32_t>& cluster,
                                    const SampledPoints& above, std::uint32_t width) {
  if (cluster.empty() || width == 0) return std::nullopt;
  int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  for (auto i : cluster) {
    const auto src = above.source_index[i];
    const int u = static_cast<int>(src % width), v = static_cast<int>(src / width);
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u);
    v1 = std::max(v1, v);
  }
  return ImageBox{u0, v0, u1 - u0 + 1, v1 - v0 + 1};
}

}  // namespace

MaybeError ValidateTabletopConfig(const TabletopPlannerConfig& c) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!(std::isfinite(c.voxel_size_m) && c.voxel_size_m >= 0)) {
    return InvalidArgument("voxel_size_m", "must be >= 0 (0 disables downsampling)");
  }
  if (!positive(c.plane_distance_m)) return InvalidArgument("plane_distance_m", "must be > 0");
  if (c.plane_iterations < 1) return InvalidArgument("plane_iterations", "must be >= 1");
  if (!(c.plane_max_tilt_deg > 0 && c.plane_max_tilt_deg <= 90)) {
    return InvalidArgument("plane_max_tilt_deg", "must be in (0, 90]");
  }
  if (!positive(c.cluster_tolerance_m))
    return InvalidArgument("cluster_tolerance_m", "must be > 0");
  if (c.min_cluster_points < 1) return InvalidArgument("min_cluster_points", "must be >= 1");
  if (c.max_cluster_points < c.min_cluster_points) {
    return InvalidArgument("max_cluster_points", "must be >= min_cluster_points");
  }
  if (!(std::isfinite(c.min_object_height_m) && c.min_object_height_m >= 0)) {
    return InvalidArgument("min_object_height_m", "must be >= 0");
  }
  if (!(c.max_object_height_m > c.min_object_height_m && std::isfinite(c.max_object_height_m))) {
    return InvalidArgument("max_object_height_m", "must exceed min_object_height_m");
  }
  if (!(std::isfinite(c.object_clearance_m) && c.object_clearance_m >= 0)) {
    return InvalidArgument("object_clearance_m", "must be >= 0");
  }
  if (!(std::isfinite(c.box_margin_m) && c.box_margin_m >= 0)) {
    return InvalidArgument("box_margin_m", "must be >= 0");
  }
  return std::nullopt;
}

TabletopPlanner::TabletopPlanner(TabletopPlannerConfig config) : config_(std::move(config)) {
  GRASPD_CHECK_MSG(!ValidateTabletopConfig(config_), "invalid TabletopPlannerConfig");
}

Result<PlanResult> TabletopPlanner::Plan(const PointCloud& cloud, const TabletopRequest& req,
                                         const StopToken& stop) const {
  if (auto e = ValidateRequest(cloud, req)) return *e;
  PlanResult result;
  StageClock clock(result.timings);
  const auto finish = [&](std::string reason) -> Result<PlanResult> {
    result.total_ms = clock.TotalMs();
    if (result.grasps.empty() && result.reason.empty()) result.reason = std::move(reason);
    return std::move(result);
  };

  if (auto e = stop.Check("crop")) return *e;
  SampledPoints cropped = CropToWorkspace(cloud, req.workspace);
  result.input_points = cropped.size();
  clock.Lap("crop");
  if (cropped.size() == 0) return finish("no finite points inside the workspace");

  if (auto e = stop.Check("downsample")) return *e;
  SampledPoints sampled =
      config_.voxel_size_m > 0
          ? VoxelDownsample(cropped, static_cast<float>(config_.voxel_size_m)).points
          : std::move(cropped);
  result.downsampled_points = sampled.size();
  clock.Lap("downsample");

  if (auto e = stop.Check("plane")) return *e;
  SupportPlaneConfig plane_cfg;
  plane_cfg.distance_threshold_m = config_.plane_distance_m;
  plane_cfg.max_iterations = config_.plane_iterations;
  plane_cfg.max_tilt_deg = config_.plane_max_tilt_deg;
  plane_cfg.seed = config_.seed;
  if (req.gravity_F) plane_cfg.gravity = req.gravity_F->normalized();
  std::optional<SupportPlaneResult> plane =
      EstimateSupportPlane(sampled, plane_cfg, req.sensor_origin_F);
  clock.Lap("plane");
  if (!plane) return finish("no support plane found in the workspace");
  result.support_plane = plane->plane;
  result.support_inliers = plane->inliers.size();

  if (auto e = stop.Check("cluster")) return *e;
  const Plane& P = plane->plane;
  SampledPoints above;
  above.reserve(sampled.size() / 4);
  for (std::size_t i = 0; i < sampled.size(); ++i) {
    const double h = P.SignedDistance(sampled.points[i].cast<double>());
    if (h > config_.object_clearance_m && h <= config_.max_object_height_m) {
      above.push_back(sampled.points[i], sampled.source_index[i]);
    }
  }
  EuclideanClusterConfig cluster_cfg;
  cluster_cfg.tolerance_m = config_.cluster_tolerance_m;
  cluster_cfg.min_points = static_cast<std::size_t>(config_.min_cluster_points);
  cluster_cfg.max_points = static_cast<std::size_t>(config_.max_cluster_points);
  const auto clusters = ExtractEuclideanClusters(above.points, cluster_cfg);
  clock.Lap("cluster");

  if (auto e = stop.Check("boxes")) return *e;
  const SupportFootprint footprint(sampled.points, plane->inliers, P);
  std::vector<BoxFit> fits;
  for (const auto& cluster : clusters) {
    if (result.objects.size() >= req.max_objects) break;
    BoxFit fit = FitSupportAlignedBox(above.points, cluster, P, 0.0);
    double top = 0;
    for (auto i : cluster) top = std::max(top, P.SignedDistance(above.points[i].cast<double>()));
    if (top < config_.min_object_height_m) continue;
    if (!footprint.Supports(fit.centroid)) continue;
    DetectedObject obj;
    obj.id = static_cast<std::uint32_t>(result.objects.size() + 1);
    obj.centroid_F = fit.centroid;
    obj.point_count = cluster.size();
    obj.collision_box = fit.box;
    obj.collision_box.size_m.array() += 2 * config_.box_margin_m;
    if (cloud.organized()) obj.image_box = PixelBounds(cluster, above, cloud.width);
    result.objects.push_back(std::move(obj));
    fits.push_back(fit);
    if (req.keep_object_points) {
      std::vector<Eigen::Vector3f>& pts = result.object_points.emplace_back();
      pts.reserve(cluster.size());
      for (auto i : cluster) pts.push_back(above.points[i]);
    }
  }
  clock.Lap("boxes");

  if (auto e = stop.Check("grasps")) return *e;
  const std::optional<PinholeProjection> cam = EstimateProjection(cloud);
  for (std::size_t k = 0; k < result.objects.size(); ++k) {
    DetectedObject& obj = result.objects[k];
    if (req.target_object_id && obj.id != *req.target_object_id) continue;
    if (req.target_image_box) {
      if (!obj.image_box) continue;
      const ImageBox& b = *obj.image_box;
      if (!req.target_image_box->Contains(b.x + b.width / 2, b.y + b.height / 2)) continue;
    }
    BoxGraspInput in{fits[k].box, fits[k].centroid, P.normal, req.sensor_origin_F, obj.id};
    BoxGraspResult grasps = PlanBoxGrasps(in, req.gripper);
    obj.no_grasp_reason = grasps.no_grasp_reason;
    for (Grasp& g : grasps.grasps) {
      if (cam) g.image_grasp = ProjectGrasp(g, req.gripper, *cam);
      result.grasps.push_back(std::move(g));
    }
  }
  RankGrasps(result.grasps, req.max_grasps);
  clock.Lap("grasps");

  if (result.objects.empty()) return finish("no objects found on the support plane");
  if (req.target_object_id || req.target_image_box) {
    return finish("no grasp for the target: no object matches it or it does not fit the gripper");
  }
  return finish("no object fits the gripper");
}

}  // namespace graspd
