#include "core/pipelines/detection/detection_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/grasp/rank_grasps.h"
#include "core/object_segmentation/parallel_segmentation.h"
#include "core/pipelines/detection/object_in_frame.h"
#include "core/planning/organized_projection.h"
#include "core/segmentation/oriented_box_fitter.h"

namespace graspd {
namespace {

using internal::CompletedSurface;
using internal::ContextFor;
using internal::CutObjectInFrame;
using internal::DetectionScene;
using internal::ObjectInFrame;
using internal::ObstaclesAround;
using internal::PrepareScene;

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
  DetectionPlanResult out;
  PlanResult& plan = out.plan;
  StageClock clock(plan.timings);
  auto finish = [&](std::string reason) -> Result<DetectionPlanResult> {
    plan.total_ms = clock.TotalMs();
    if (plan.grasps.empty() && plan.reason.empty()) plan.reason = std::move(reason);
    return std::move(out);
  };

  if (MaybeError e = stop.Check("detect")) return *e;
  Result<std::vector<Detection>> detections = detector_.Detect(*images.color, "rgbd.color");
  if (!detections.ok()) return detections.error();
  out.detections = std::move(detections).value();
  clock.Lap("detect");

  if (MaybeError e = stop.Check("plane")) return *e;
  DetectionScene scene = PrepareScene(images, config_, request.gravity_C);
  plan.input_points = scene.organized.CountFinite();
  plan.downsampled_points = scene.obstacles.size();
  if (scene.plane) {
    plan.support_plane = scene.plane->plane;
    plan.support_inliers = scene.plane->inliers.size();
  }
  clock.Lap("plane");

  if (MaybeError e = stop.Check("labelled_clouds")) return *e;
  std::vector<LabelledCloud> labelled;
  std::vector<std::optional<Plane>> supports;  // what each object stands on
  const auto scene_support = [&plan] { return plan.support_plane; };
  for (const Detection& d : out.detections) {
    if (!request.target_class.empty() && d.label != request.target_class) continue;
    if (labelled.size() >= (request.target_class.empty() ? request.max_objects : 1)) break;
    Result<ObjectInFrame> object = CutObjectInFrame(scene.organized, scene_support, d,
                                                    static_cast<std::uint32_t>(labelled.size() + 1),
                                                    request.gravity_C, config_, "detection");
    if (!object.ok()) continue;
    labelled.push_back(std::move(object->labelled));
    supports.push_back(object->support);
  }
  clock.Lap("labelled_clouds");
  if (labelled.empty()) {
    return finish(request.target_class.empty()
                      ? "no objects detected"
                      : "no '" + request.target_class + "' detected (saw " + Seen(out.detections) +
                            ")");
  }

  if (MaybeError e = stop.Check("segment")) return *e;
  // One context for every object; with a target there is one object and its own support.
  const std::optional<Plane> shared_support =
      request.target_class.empty() ? plan.support_plane : supports.front();
  if (!request.target_class.empty() && shared_support) {
    plan.support_plane = shared_support;
    plan.support_inliers = 0;
  }
  const SegmentationContext context = ContextFor(shared_support, request.gravity_C);
  const ClassMethodTable table =
      request.method_overrides.empty() ? table_ : table_.With(request.method_overrides);
  std::vector<Result<ObjectSegment>> segments =
      SegmentObjects(labelled, table, context, config_.segmentation, config_.threads);
  clock.Lap("segment");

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
    const std::optional<Plane>& support = supports[k];
    const PointCloud surface = CompletedSurface(segment, support, config_.completion_step_m);
    std::vector<std::uint32_t> all(surface.size());
    for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    const BoxFit fit = support ? FitSupportAlignedBox(surface.points, all, *support, 0.0, true)
                               : FitPcaBox(surface.points, all);
    obj.collision_box = fit.box;
    obj.centroid_F = fit.centroid;

    const PointCloud obstacles =
        ObstaclesAround(scene.obstacles, surface, static_cast<float>(config_.obstacle_exclusion_m));
    AntipodalRequest grasp_request;
    grasp_request.object = &surface;
    grasp_request.scene = &obstacles;
    grasp_request.support_plane_F = support;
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
  RankGrasps(plan.grasps, request.max_grasps);
  clock.Lap("grasps");
  return finish("no antipodal grasp fits the gripper on the detected objects");
}

}  // namespace graspd
