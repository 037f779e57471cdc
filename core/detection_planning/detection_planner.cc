#include "core/detection_planning/detection_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/detection/labelled_cloud.h"
#include "core/mesh/point_kd_tree.h"
#include "core/object_segmentation/parallel_segmentation.h"
#include "core/planning/organized_projection.h"
#include "core/segmentation/oriented_box_fitter.h"
#include "core/segmentation/support_plane_estimator.h"
#include "core/segmentation/voxel_downsampler.h"

namespace graspd {
namespace {

using Clock = std::chrono::steady_clock;

struct Scene {
  PointCloud organized;  // every pixel, frame C
  PointCloud obstacles;  // downsampled finite points, frame C
  std::optional<SupportPlaneResult> plane;
};

std::string Seen(const std::vector<Detection>& detections) {
  if (detections.empty()) return "nothing";
  std::string s;
  for (std::size_t i = 0; i < detections.size() && i < 8; ++i) {
    char conf[16];
    std::snprintf(conf, sizeof conf, "%.2f", detections[i].confidence);
    s += (i ? ", " : "") + detections[i].label + " " + conf;
  }
  if (detections.size() > 8) s += ", ...";
  return s;
}

Scene PrepareScene(const RgbdImages& images, const DetectionPlannerConfig& config,
                   const std::optional<Eigen::Vector3d>& gravity_C) {
  Scene scene;
  scene.organized = BackProjectRgbd(images);
  SampledPoints finite;
  finite.reserve(scene.organized.size() / 2);
  for (std::size_t i = 0; i < scene.organized.size(); ++i) {
    if (IsFinite(scene.organized.points[i])) {
      finite.push_back(scene.organized.points[i], static_cast<std::uint32_t>(i));
    }
  }
  SampledPoints sampled = VoxelDownsample(finite, static_cast<float>(config.scene_voxel_m)).points;
  SupportPlaneConfig plane_config;
  plane_config.distance_threshold_m = config.plane_distance_m;
  if (gravity_C) plane_config.gravity = gravity_C->normalized();
  scene.plane = EstimateSupportPlane(sampled, plane_config, Eigen::Vector3d::Zero());
  scene.obstacles = PointCloud::Unorganized(std::move(sampled.points), "");
  return scene;
}

// The points of a detection box that can be the detected object: not the
// support plane or beyond it, and within the depth band around the box centre.
void KeepForeground(LabelledCloud& object, const std::optional<Plane>& plane,
                    const DetectionPlannerConfig& config, std::uint32_t image_width) {
  const ImageBox& b = object.detection.box;
  std::vector<float> central;
  for (std::size_t i = 0; i < object.cloud.size(); ++i) {
    const int u = static_cast<int>(object.pixel_indices[i] % image_width);
    const int v = static_cast<int>(object.pixel_indices[i] / image_width);
    if (3 * (u - b.x) >= b.width && 3 * (u - b.x) < 2 * b.width && 3 * (v - b.y) >= b.height &&
        3 * (v - b.y) < 2 * b.height) {
      central.push_back(object.cloud.points[i].z());
    }
  }
  float z_mid = std::numeric_limits<float>::quiet_NaN();
  if (!central.empty() && config.foreground_depth_band_m > 0) {
    auto mid = central.begin() + static_cast<std::ptrdiff_t>(central.size() / 2);
    std::nth_element(central.begin(), mid, central.end());
    z_mid = *mid;
  }
  PointCloud kept;
  std::vector<std::uint32_t> pixels;
  for (std::size_t i = 0; i < object.cloud.size(); ++i) {
    const Eigen::Vector3f& p = object.cloud.points[i];
    if (plane && plane->SignedDistance(p.cast<double>()) < config.support_clearance_m) continue;
    if (std::isfinite(z_mid) && std::abs(p.z() - z_mid) > config.foreground_depth_band_m) continue;
    kept.points.push_back(p);
    if (object.cloud.has_colors()) kept.colors.push_back(object.cloud.colors[i]);
    pixels.push_back(object.pixel_indices[i]);
  }
  kept.width = static_cast<std::uint32_t>(kept.points.size());
  kept.frame_id = object.cloud.frame_id;
  object.cloud = std::move(kept);
  object.pixel_indices = std::move(pixels);
}

// The scene without the object's own surface: those points are what the hand
// closes on, not obstacles.
PointCloud ObstaclesAround(const PointCloud& scene, const PointCloud& object, float exclusion_m) {
  const PointKdTree tree(object.points);
  std::vector<Eigen::Vector3f> kept;
  kept.reserve(scene.size());
  for (const Eigen::Vector3f& p : scene.points) {
    if (!tree.AnyWithin(p, exclusion_m)) kept.push_back(p);
  }
  return PointCloud::Unorganized(std::move(kept), scene.frame_id);
}

MaybeError ValidateRequest(const RgbdImages& images, const DetectionPlanRequest& request,
                           const ObjectDetector& detector) {
  if (!images.color) {
    return InvalidArgument("rgbd.color", "pipeline B needs the colour image to detect objects");
  }
  const bool any_depth = std::any_of(images.depth.depth_m.begin(), images.depth.depth_m.end(),
                                     [](float z) { return z > 0 && std::isfinite(z); });
  if (!any_depth) return InvalidArgument("rgbd.depth", "no pixel has a valid depth");
  if (!request.target_class.empty() && !detector.ClassId(request.target_class)) {
    return InvalidArgument("target.class_name",
                           "'" + request.target_class + "' is not one of the detector's " +
                               std::to_string(detector.class_names().size()) + " classes");
  }
  if (request.gravity_C && !(request.gravity_C->allFinite() && request.gravity_C->norm() > 1e-9)) {
    return InvalidArgument("gravity", "must be finite and non-zero");
  }
  return ValidateGripper(request.gripper, "gripper");
}

}  // namespace

DetectionPlanner::DetectionPlanner(const ObjectDetector& detector, const ClassMethodTable& table,
                                   DetectionPlannerConfig config)
    : detector_(detector), table_(table), config_(std::move(config)) {
  GRASPD_CHECK_MSG(config_.scene_voxel_m > 0 && config_.plane_distance_m > 0,
                   "invalid DetectionPlannerConfig");
}

Result<DetectionPlanResult> DetectionPlanner::Plan(const RgbdImages& images,
                                                   const DetectionPlanRequest& request,
                                                   const StopToken& stop) const {
  if (MaybeError e = ValidateRequest(images, request, detector_)) return *e;
  const auto t_start = Clock::now();
  DetectionPlanResult out;
  PlanResult& plan = out.plan;
  auto lap = [&plan, t = Clock::now()](const char* stage) mutable {
    plan.timings.push_back({stage, MillisecondsSince(t)});
    t = Clock::now();
  };
  auto finish = [&](std::string reason) -> Result<DetectionPlanResult> {
    plan.total_ms = MillisecondsSince(t_start);
    if (plan.grasps.empty() && plan.reason.empty()) plan.reason = std::move(reason);
    return std::move(out);
  };

  if (MaybeError e = stop.Check("detect")) return *e;
  Result<std::vector<Detection>> detections = detector_.Detect(*images.color, "rgbd.color");
  if (!detections.ok()) return detections.error();
  out.detections = std::move(detections).value();
  lap("detect");

  if (MaybeError e = stop.Check("plane")) return *e;
  Scene scene = PrepareScene(images, config_, request.gravity_C);
  plan.input_points = scene.organized.CountFinite();
  plan.downsampled_points = scene.obstacles.size();
  if (scene.plane) {
    plan.support_plane = scene.plane->plane;
    plan.support_inliers = scene.plane->inliers.size();
  }
  lap("plane");

  if (MaybeError e = stop.Check("labelled_clouds")) return *e;
  std::vector<LabelledCloud> labelled;
  for (const Detection& d : out.detections) {
    if (!request.target_class.empty() && d.label != request.target_class) continue;
    if (labelled.size() >= (request.target_class.empty() ? request.max_objects : 1)) break;
    Result<LabelledCloud> cut =
        CutLabelledCloud(scene.organized, d, static_cast<std::uint32_t>(labelled.size() + 1));
    if (!cut.ok()) continue;
    KeepForeground(*cut, plan.support_plane, config_, images.intrinsics.width_px);
    labelled.push_back(std::move(cut).value());
  }
  lap("labelled_clouds");
  if (labelled.empty()) {
    return finish(request.target_class.empty()
                      ? "no objects detected"
                      : "no '" + request.target_class + "' detected (saw " + Seen(out.detections) +
                            ")");
  }

  if (MaybeError e = stop.Check("segment")) return *e;
  SegmentationContext context;
  if (request.gravity_C) {
    context.up_F = -request.gravity_C->normalized();
  } else if (scene.plane) {
    context.up_F = scene.plane->plane.normal;
  }
  if (scene.plane) context.support_plane_F = scene.plane->plane;
  const ClassMethodTable table =
      request.method_overrides.empty() ? table_ : table_.With(request.method_overrides);
  std::vector<Result<ObjectSegment>> segments =
      SegmentObjects(labelled, table, context, config_.segmentation, config_.threads);
  lap("segment");

  if (MaybeError e = stop.Check("grasps")) return *e;
  const PinholeProjection camera{images.intrinsics.fx_px, images.intrinsics.fy_px,
                                 images.intrinsics.cx_px, images.intrinsics.cy_px};
  for (std::size_t k = 0; k < labelled.size(); ++k) {
    const LabelledCloud& object = labelled[k];
    DetectedObject obj;
    obj.id = object.id;
    obj.label = object.detection.label;
    obj.confidence = object.detection.confidence;
    obj.image_box = object.detection.box;
    if (!segments[k].ok()) {
      obj.no_grasp_reason = segments[k].error().ToString();
      plan.objects.push_back(std::move(obj));
      out.object_clouds.emplace_back();
      continue;
    }
    ObjectSegment& segment = segments[k].value();
    obj.segmentation = SegmentationMethodName(segment.method);
    obj.point_count = segment.points.size();
    if (segment.points.empty()) {
      obj.no_grasp_reason = "segmentation kept no points: " + segment.reason;
      plan.objects.push_back(std::move(obj));
      out.object_clouds.emplace_back();
      continue;
    }
    std::vector<std::uint32_t> all(segment.points.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    const BoxFit fit = scene.plane ? FitSupportAlignedBox(segment.points.points, all,
                                                          scene.plane->plane, 0.0, true)
                                   : FitPcaBox(segment.points.points, all);
    obj.collision_box = fit.box;
    obj.centroid_F = fit.centroid;

    const PointCloud obstacles = ObstaclesAround(scene.obstacles, segment.points,
                                                 static_cast<float>(config_.obstacle_exclusion_m));
    AntipodalRequest grasp_request;
    grasp_request.object = &segment.points;
    grasp_request.scene = &obstacles;
    if (scene.plane) grasp_request.support_plane_F = scene.plane->plane;
    grasp_request.gripper = request.gripper;
    grasp_request.object_id = obj.id;
    Result<AntipodalResult> grasps = SampleAntipodalGrasps(grasp_request, config_.antipodal, stop);
    if (!grasps.ok()) return grasps.error();
    if (grasps->grasps.empty()) obj.no_grasp_reason = grasps->reason;
    for (Grasp& g : grasps->grasps) {
      g.image_grasp = ProjectGrasp(g, request.gripper, camera);
      plan.grasps.push_back(std::move(g));
    }
    plan.objects.push_back(std::move(obj));
    out.object_clouds.push_back(std::move(segment.points));
  }
  std::stable_sort(plan.grasps.begin(), plan.grasps.end(),
                   [](const Grasp& a, const Grasp& b) { return a.score > b.score; });
  if (plan.grasps.size() > request.max_grasps) plan.grasps.resize(request.max_grasps);
  lap("grasps");
  return finish("no antipodal grasp fits the gripper on the detected objects");
}

}  // namespace graspd
