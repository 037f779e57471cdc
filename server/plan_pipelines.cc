#include "server/plan_pipelines.h"

#include <algorithm>
#include <chrono>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/detection_planning/detection_planner.h"
#include "core/generative/depth_grasp_planner.h"
#include "server/scene_decoding.h"
#include "server/target_finder.h"

namespace graspd::server {
namespace {

using Clock = std::chrono::steady_clock;

void RankAndCap(std::vector<Grasp>& grasps, std::size_t max_grasps) {
  std::stable_sort(grasps.begin(), grasps.end(),
                   [](const Grasp& a, const Grasp& b) { return a.score > b.score; });
  if (grasps.size() > max_grasps) grasps.resize(max_grasps);
}

// Pipeline A's segmentation, then antipodal grasps on each object's points
// with every object as an obstacle.
Result<PlanResult> PlanAntipodalOnCloud(const PointCloud& cloud, const PlanSettings& settings,
                                        const ServerConfig& config, const StopToken& stop) {
  TabletopRequest request = settings.request;
  request.keep_object_points = true;
  const TabletopPlanner segmenter(settings.planner_config);
  Result<PlanResult> segmented = segmenter.Plan(cloud, request, stop);
  if (!segmented.ok()) return segmented.error();
  PlanResult plan = std::move(segmented).value();
  plan.grasps.clear();
  const auto start = Clock::now();
  std::vector<Eigen::Vector3f> all;
  for (const auto& points : plan.object_points) all.insert(all.end(), points.begin(), points.end());
  const PointCloud obstacles = PointCloud::Unorganized(std::move(all), cloud.frame_id);
  for (std::size_t k = 0; k < plan.objects.size(); ++k) {
    DetectedObject& object = plan.objects[k];
    if (request.target_object_id && object.id != *request.target_object_id) continue;
    const PointCloud points = PointCloud::Unorganized(plan.object_points[k], cloud.frame_id);
    AntipodalRequest grasp_request;
    grasp_request.object = &points;
    grasp_request.scene = &obstacles;
    grasp_request.support_plane_F = plan.support_plane;
    grasp_request.gripper = request.gripper;
    grasp_request.sensor_origin_F = request.sensor_origin_F;
    grasp_request.object_id = object.id;
    Result<AntipodalResult> grasps = SampleAntipodalGrasps(grasp_request, config.antipodal, stop);
    if (!grasps.ok()) return grasps.error();
    object.no_grasp_reason = grasps->grasps.empty() ? grasps->reason : "";
    for (Grasp& g : grasps->grasps) plan.grasps.push_back(std::move(g));
  }
  RankAndCap(plan.grasps, request.max_grasps);
  plan.timings.push_back({"antipodal", MillisecondsSince(start)});
  plan.reason = plan.grasps.empty()
                    ? (plan.objects.empty() ? plan.reason : "no antipodal grasp fits the gripper")
                    : "";
  return plan;
}

Result<PlanOutcome> PlanGenerative(const RgbdImages& images, const PlanSettings& settings,
                                   const PipelineModels& models, const StopToken& stop) {
  PlanOutcome out;
  DepthPlanRequest request;
  request.depth = &images.depth;
  request.color = images.color ? &*images.color : nullptr;
  request.intrinsics = images.intrinsics;
  request.gripper = settings.request.gripper;
  request.max_grasps = settings.request.max_grasps;
  request.target_box = settings.request.target_image_box;
  if (!settings.target_class.empty()) {
    v1::Target by_class;
    by_class.set_class_name(settings.target_class);
    Result<TargetSpec> spec = ConvertTargetSpec(by_class, models, "target");
    if (!spec.ok()) return spec.error();
    const auto start = Clock::now();
    Result<FoundTarget> found = FindTargetInFrame(*spec, images, models, "target");
    if (!found.ok()) return found.error();
    out.detections = std::move(found->detections);
    out.plan.timings.push_back({"detect", MillisecondsSince(start)});
    if (!found->detection) {
      out.plan.reason = "no '" + settings.target_class + "' detected";
      return out;
    }
    request.target_box = found->detection->box;
  }
  Result<DepthPlanResult> planned = models.depth_planner().Plan(request, stop);
  if (!planned.ok()) return planned.error();
  out.plan.grasps = std::move(planned->grasps_C);
  out.plan.timings.insert(out.plan.timings.end(), planned->timings.begin(), planned->timings.end());
  out.plan.reason = planned->reason;
  out.plan.input_points = static_cast<std::size_t>(
      std::count_if(images.depth.depth_m.begin(), images.depth.depth_m.end(),
                    [](float z) { return z > 0 && std::isfinite(z); }));
  return out;
}

Result<PlanOutcome> PlanDetection(const RgbdImages& images, const PlanSettings& settings,
                                  const ServiceContext& service, const StopToken& stop) {
  Result<const ObjectDetector*> detector = RequireDetector(*service.models);
  if (!detector.ok()) return detector.error();
  const ServerConfig& config = service.config;
  DetectionPlannerConfig planner_config;
  planner_config.segmentation = config.segmentation;
  planner_config.antipodal = config.antipodal;
  planner_config.threads = config.segmentation_threads;
  const DetectionPlanner planner(**detector, service.models->segmentation_table, planner_config);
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

}  // namespace

Result<PlanOutcome> RunPlanPipeline(const v1::PlanGraspsRequest& request,
                                    const PlanSettings& settings, const ServiceContext& service,
                                    const StopToken& stop) {
  if (MaybeError e = stop.Check("decode")) return *e;
  const auto decode_start = Clock::now();
  Result<PlanOutcome> outcome = Error{};
  if (settings.route == PlanRoute::kDetection || settings.route == PlanRoute::kGenerative) {
    Result<RgbdImages> images = DecodeRgbdFrame(request.rgbd(), "rgbd");
    if (!images.ok()) return images.error();
    const double decode_ms = MillisecondsSince(decode_start);
    outcome = settings.route == PlanRoute::kDetection
                  ? PlanDetection(*images, settings, service, stop)
                  : PlanGenerative(*images, settings, *service.models, stop);
    if (!outcome.ok()) return outcome;
    outcome->frame_id = request.rgbd().depth().frame_id();
    outcome->decode_ms = decode_ms;
  } else {
    Result<std::shared_ptr<const PointCloud>> cloud = DecodeScene(request, service.scenes);
    if (!cloud.ok()) return cloud.error();
    const double decode_ms = MillisecondsSince(decode_start);
    if (MaybeError e = CheckWorkspaceFrame(settings, (*cloud)->frame_id)) return *e;
    Result<PlanResult> plan =
        settings.route == PlanRoute::kBox
            ? TabletopPlanner(settings.planner_config).Plan(**cloud, settings.request, stop)
            : PlanAntipodalOnCloud(**cloud, settings, service.config, stop);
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
