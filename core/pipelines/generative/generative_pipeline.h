#pragma once
// Pipeline C (docs/architecture.md, Pipeline C): a depth image (and colour, for networks or
// detector targets that need it) → grasp quality, angle and width maps from a
// DepthGraspPlanner (GR-ConvNet through core/generative/generative_planner.cc,
// or the analytic maps of core/generative/analytic_depth_planner.cc) → peaks
// → grasps in the camera frame C. Single frame: PlanGenerative. Closed loop
// over frames (the TrackGrasp call): GraspTrackingPipeline, each frame's best
// grasp brought into the world frame W by the camera pose and averaged by a
// GraspTracker (core/tracking/grasp_tracker.h). Metres; grasps in C or W.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stop_token.h"
#include "core/detection/object_detector.h"
#include "core/detection/target_in_frame.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/grasp/gripper.h"
#include "core/grasp/plan_result.h"
#include "core/io/rgbd_image.h"
#include "core/tracking/grasp_tracker.h"

namespace graspd {

struct GenerativeRequest {
  Gripper gripper;
  std::size_t max_grasps = 16;
  // Empty: the whole image. A class is found by the detector (its most
  // confident detection); a box masks the planner's output to it.
  TargetSpec target;
};

struct GenerativePlanResult {
  PlanResult plan;                    // grasps in C; no objects
  std::vector<Detection> detections;  // with a class target: everything the detector saw
};

// Errors of the planner (core/generative/depth_grasp_planner.h) and of
// FindTargetInFrame naming "target"; a class target not seen is OK with a
// reason. `detector` must be non-null for a class target. Thread-safe when the
// planner and detector are (both are).
Result<GenerativePlanResult> PlanGenerative(const RgbdImages& images,
                                            const GenerativeRequest& request,
                                            const DepthGraspPlanner& planner,
                                            const ObjectDetector* detector,
                                            const StopToken& stop = {});

struct GraspTrackingSetup {
  TargetSpec target;  // required: a class (with a detector) or a box
  Gripper gripper;
  GraspTrackerConfig tracking;
  // The table in W, when known: the camera's distance to it picks the
  // averaging window; else the frame's median depth.
  std::optional<Plane> table_W;
  bool crop_to_target = false;  // the planner sees only the target's box
};

struct TrackedFrameResult {
  std::optional<ImageBox> target_box;  // where the target was seen
  std::optional<Grasp> frame_grasp_W;  // this frame's best grasp
  std::string reason;                  // why there is none
  double camera_to_table_m = 0.0;
  TrackUpdate update;  // the tracker's state and average
};

// Not thread-safe: one per TrackGrasp stream. The planner and the detector
// must outlive it.
class GraspTrackingPipeline {
 public:
  // Preconditions: the tracker config valid (ValidateGraspTrackerConfig); a
  // detector for a class target.
  GraspTrackingPipeline(GraspTrackingSetup setup, const DepthGraspPlanner& planner,
                        const ObjectDetector* detector);

  // Errors of FindTargetInFrame (naming `target_field`), of the planner and of
  // GraspTracker::Add ("frame.time_s", ...). A rejected frame leaves the
  // tracker unchanged.
  Result<TrackedFrameResult> AddFrame(const RgbdImages& images, const Pose& X_WC, double time_s,
                                      const std::string& target_field);

 private:
  GraspTrackingSetup setup_;
  const DepthGraspPlanner* planner_;
  const ObjectDetector* detector_;
  GraspTracker tracker_;
};

}  // namespace graspd
