#include <algorithm>
#include <cmath>
#include <utility>

#include "core/pipelines/generative/generative_pipeline.h"

namespace graspd {

Result<GenerativePlanResult> PlanGenerative(const RgbdImages& images,
                                            const GenerativeRequest& request,
                                            const DepthGraspPlanner& planner,
                                            const ObjectDetector* detector, const StopToken& stop) {
  GenerativePlanResult out;
  StageClock clock(out.plan.timings);
  DepthPlanRequest depth_request = DepthPlanRequestFor(images);
  depth_request.gripper = request.gripper;
  depth_request.max_grasps = request.max_grasps;
  depth_request.target_box = request.target.image_box;
  if (!request.target.class_name.empty()) {
    Result<FoundTarget> found = FindTargetInFrame(request.target, images, detector, "target");
    if (!found.ok()) return found.error();
    out.detections = std::move(found->detections);
    clock.Lap("detect");
    if (!found->detection) {
      out.plan.reason = "no '";
      out.plan.reason.append(request.target.class_name).append("' detected");
      return out;
    }
    depth_request.target_box = found->detection->box;
  }
  Result<DepthPlanResult> planned = planner.Plan(depth_request, stop);
  if (!planned.ok()) return planned.error();
  out.plan.grasps = std::move(planned->grasps_C);
  out.plan.timings.insert(out.plan.timings.end(), planned->timings.begin(), planned->timings.end());
  out.plan.reason = planned->reason;
  out.plan.input_points = static_cast<std::size_t>(
      std::count_if(images.depth.depth_m.begin(), images.depth.depth_m.end(),
                    [](float z) { return z > 0 && std::isfinite(z); }));
  return out;
}

}  // namespace graspd
