#include "server/planning/plan_pipelines.h"

#include <chrono>
#include <string>

#include "core/pipelines/capture/capture_pipeline.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "core/pipelines/generative/generative_pipeline.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "server/conversion/scene_decoding.h"
#include "server/planning/pipeline_configs.h"
#include "server/planning/target_finder.h"

namespace graspd::server {
namespace {

using Clock = std::chrono::steady_clock;

Result<PlanOutcome> PlanGenerativeFrame(const RgbdImages& images, const PlanSettings& settings,
                                        const PipelineModels& models, const StopToken& stop) {
  GenerativeRequest request;
  request.gripper = settings.request.gripper;
  request.max_grasps = settings.request.max_grasps;
  request.target.image_box = settings.request.target_image_box;
  const ObjectDetector* detector = nullptr;
  if (!settings.target_class.empty()) {
    v1::Target by_class;
    by_class.set_class_name(settings.target_class);
    Result<TargetSpec> spec = ConvertTargetSpec(by_class, models, "target");
    if (!spec.ok()) return spec.error();
    request.target = std::move(spec).value();
    detector = models.detector.get();
  }
  Result<GenerativePlanResult> planned =
      PlanGenerative(images, request, models.depth_planner(), detector, stop);
  if (!planned.ok()) return planned.error();
  PlanOutcome out;
  out.plan = std::move(planned->plan);
  out.detections = std::move(planned->detections);
  return out;
}

Result<PlanOutcome> PlanDetection(const RgbdImages& images, const PlanSettings& settings,
                                  const ServiceContext& service, const StopToken& stop) {
  Result<const ObjectDetector*> detector = RequireDetector(*service.models);
  if (!detector.ok()) return detector.error();
  const DetectionPlanner planner(**detector, service.models->segmentation_table,
                                 DetectionConfigFrom(service.config));
  DetectionPlanRequest request;
  request.target_class = settings.target_class;
  request.gripper = settings.request.gripper;
  request.gravity_C = settings.request.gravity_F;
  request.method_overrides = settings.method_overrides;
  request.max_grasps = settings.request.max_grasps;
  request.max_objects = settings.request.max_objects;
  Result<DetectionPlanResult> planned = planner.Plan(images, request, stop);
  if (!planned.ok()) return planned.error();
  PlanOutcome out;
  out.plan = std::move(planned->plan);
  out.detections = std::move(planned->detections);
  return out;
}

// The request field that holds the scene, for errors about the scene as a whole.
const char* SceneField(const v1::PlanGraspsRequest& request) {
  switch (request.scene_case()) {
    case v1::PlanGraspsRequest::kCloud:
      return "cloud";
    case v1::PlanGraspsRequest::kCloudFile:
      return "cloud_file";
    case v1::PlanGraspsRequest::kRgbd:
      return "rgbd";
    case v1::PlanGraspsRequest::kSceneName:
      return "scene_name";
    case v1::PlanGraspsRequest::SCENE_NOT_SET:
      break;
  }
  return "scene";
}

// Pipeline D's answer in PlanGrasps' terms: the object standing on the ground
// (id 1) with its box, the ground as the support plane, the best grasp of each
// view, at most `max_grasps`.
PlanResult MultiViewPlanResult(CaptureResult capture, std::size_t max_grasps) {
  PlanResult plan;
  plan.input_points = capture.sparse_points;
  plan.timings = std::move(capture.timings);
  plan.reason = capture.reason;
  if (capture.ground_inliers > 0) {
    plan.support_plane = capture.ground_W;
    plan.support_inliers = capture.ground_inliers;
  }
  if (capture.object_W.size() > 0) {
    DetectedObject object;
    object.id = 1;
    object.collision_box = capture.object_box_W;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : capture.object_W.points) sum += p.cast<double>();
    object.centroid_F = sum / static_cast<double>(capture.object_W.size());
    object.point_count = capture.object_W.size();
    object.segmentation = "ground_object";
    if (capture.grasps_W.empty()) object.no_grasp_reason = capture.reason;
    plan.objects.push_back(std::move(object));
  }
  plan.grasps = std::move(capture.grasps_W);
  for (Grasp& g : plan.grasps) g.object_id = 1;
  if (plan.grasps.size() > max_grasps) {
    plan.grasps.erase(plan.grasps.begin() + static_cast<std::ptrdiff_t>(max_grasps),
                      plan.grasps.end());
  }
  return plan;
}

// PLANNER_MULTI_VIEW: pipeline D after structure from motion (PlanCaptureCloud)
// on the scene, a cloud fused from the views at settings.view_poses; up is
// against the request's gravity when given.
Result<PlanOutcome> PlanMultiViewScene(const v1::PlanGraspsRequest& request,
                                       const PlanSettings& settings, const ServiceContext& service,
                                       const std::string& client, const DecodeLimits& limits,
                                       const StopToken& stop) {
  const auto decode_start = Clock::now();
  Result<std::shared_ptr<const PointCloud>> cloud =
      DecodeScene(request, service.scenes, client, limits);
  if (!cloud.ok()) return cloud.error();
  const double decode_ms = MillisecondsSince(decode_start);
  const PointCloud& scene = **cloud;
  if (MaybeError e = CheckWorkspaceFrame(settings, scene.frame_id)) return *e;
  if (scene.organized()) {
    std::string why = "an organized cloud (";
    why.append(std::to_string(scene.width))
        .append("x")
        .append(std::to_string(scene.height))
        .append(
            ") is a single sensor view; PLANNER_MULTI_VIEW plans on a cloud fused from "
            "several views");
    return InvalidArgument(SceneField(request), why);
  }
  CaptureCloudInput input;
  input.frame_id = scene.frame_id;
  input.X_WC = settings.view_poses;
  if (settings.request.gravity_F) input.up_W = -*settings.request.gravity_F;
  input.workspace_W = settings.request.workspace;
  input.gripper = settings.request.gripper;
  CaptureOptions options = CaptureOptionsFrom(service.config);
  if (settings.multi_view_plane_distance_m > 0) {
    options.cleaning.plane_distance_m = settings.multi_view_plane_distance_m;
  }
  Result<CaptureResult> capture =
      PlanCaptureCloud(scene, input, options, &service.models->depth_planner(), stop);
  if (!capture.ok()) return capture.error();
  PlanOutcome out;
  out.plan = MultiViewPlanResult(std::move(capture).value(), settings.request.max_grasps);
  out.frame_id = scene.frame_id;
  out.decode_ms = decode_ms;
  return out;
}

}  // namespace

Result<PlanOutcome> RunPlanPipeline(const v1::PlanGraspsRequest& request,
                                    const PlanSettings& settings, const ServiceContext& service,
                                    const std::string& client, const StopToken& stop) {
  if (MaybeError e = stop.Check("decode")) return *e;
  const auto decode_start = Clock::now();
  // Holds the decoded scene's bytes of limits.max_decoded_bytes_in_flight until we return.
  ByteReservation decoded;
  const DecodeLimits limits = service.DecodeLimitsFor(decoded);
  Result<PlanOutcome> outcome = Error{};
  if (settings.route == PlanRoute::kMultiView) {
    outcome = PlanMultiViewScene(request, settings, service, client, limits, stop);
    if (!outcome.ok()) return outcome;
  } else if (settings.route == PlanRoute::kDetection || settings.route == PlanRoute::kGenerative) {
    Result<RgbdImages> images = DecodeRgbdFrame(request.rgbd(), "rgbd", limits);
    if (!images.ok()) return images.error();
    const double decode_ms = MillisecondsSince(decode_start);
    outcome = settings.route == PlanRoute::kDetection
                  ? PlanDetection(*images, settings, service, stop)
                  : PlanGenerativeFrame(*images, settings, *service.models, stop);
    if (!outcome.ok()) return outcome;
    outcome->frame_id = request.rgbd().depth().frame_id();
    outcome->decode_ms = decode_ms;
  } else {
    Result<std::shared_ptr<const PointCloud>> cloud =
        DecodeScene(request, service.scenes, client, limits);
    if (!cloud.ok()) return cloud.error();
    const double decode_ms = MillisecondsSince(decode_start);
    if (MaybeError e = CheckWorkspaceFrame(settings, (*cloud)->frame_id)) return *e;
    Result<PlanResult> plan =
        settings.route == PlanRoute::kBox
            ? TabletopPlanner(settings.planner_config).Plan(**cloud, settings.request, stop)
        : settings.route == PlanRoute::kAutoCloud
            ? PlanTabletopAuto(**cloud, settings.request, settings.planner_config,
                               service.config.antipodal, {}, stop)
            : PlanTabletopAntipodal(**cloud, settings.request, settings.planner_config,
                                    service.config.antipodal, stop);
    if (!plan.ok()) return plan.error();
    PlanOutcome out;
    out.plan = std::move(plan).value();
    out.frame_id = (*cloud)->frame_id;
    out.decode_ms = decode_ms;
    outcome = std::move(out);
  }
  if (!settings.arms.empty()) outcome->arm_choice = ChooseArm(settings.arms, outcome->plan.grasps);
  return outcome;
}

}  // namespace graspd::server
