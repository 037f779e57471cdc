#include <cmath>
#include <utility>

#include "core/generative/depth_checks.h"
#include "core/pipelines/generative/generative_pipeline.h"

namespace graspd {

GraspTrackingPipeline::GraspTrackingPipeline(GraspTrackingSetup setup,
                                             const DepthGraspPlanner& planner,
                                             const ObjectDetector* detector)
    : setup_(std::move(setup)), planner_(&planner), detector_(detector), tracker_(setup_.tracking) {
  GRASPD_CHECK_MSG(setup_.target.image_box || detector_ != nullptr,
                   "a class target needs a detector");
}

Result<TrackedFrameResult> GraspTrackingPipeline::AddFrame(const RgbdImages& images,
                                                           const Pose& X_WC, double time_s,
                                                           const std::string& target_field) {
  Result<FoundTarget> found = FindTargetInFrame(setup_.target, images, detector_, target_field);
  if (!found.ok()) return found.error();
  TrackedFrameResult out;
  TrackedFrame tracked;
  tracked.time_s = time_s;
  tracked.camera_to_table_m = setup_.table_W
                                  ? std::abs(setup_.table_W->SignedDistance(X_WC.translation()))
                                  : MedianValidDepth(images.depth.depth_m);
  out.camera_to_table_m = tracked.camera_to_table_m;
  if (found->detection) {
    out.target_box = found->detection->box;
    DepthPlanRequest request = DepthPlanRequestFor(images);
    request.target_box = found->detection->box;
    request.gripper = setup_.gripper;
    request.max_grasps = 1;
    request.crop_to_target = setup_.crop_to_target;
    Result<DepthPlanResult> planned = planner_->Plan(request);
    if (!planned.ok()) return planned.error();
    if (!planned->grasps_C.empty()) {
      Grasp g = planned->grasps_C.front();
      g.X_FG = X_WC * g.X_FG;
      out.frame_grasp_W = g;
      tracked.best_grasp_W = std::move(g);
    } else {
      out.reason = planned->reason;
    }
  } else {
    out.reason = "the target was not found in this frame";
  }
  Result<TrackUpdate> update = tracker_.Add(tracked);
  if (!update.ok()) return update.error();
  out.update = std::move(update).value();
  return out;
}

}  // namespace graspd
