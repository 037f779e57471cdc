#include "server/planning/plan_pipelines.h"

#include <chrono>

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
                  : PlanGenerativeFrame(*images, settings, *service.models, stop);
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
