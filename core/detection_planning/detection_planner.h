#pragma once
// Pipeline B end to end (docs/architecture.md, Pipeline B) on one registered RGB-D frame: detect
// objects in the colour image, cut each detection's box out of the depth into
// a labelled cloud, segment every object with its class's method (in
// parallel), fit its collision box, and sample antipodal grasps on it against
// the whole scene and the support plane. Frame: the camera frame C of the
// images (x right, y down, z forward; metres). Thread-safe: Plan may run
// concurrently (the detector serialises its forward pass; everything else is
// per call). Holds references to the detector and the table, which must
// outlive it.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/common/result.h"
#include "core/common/stop_token.h"
#include "core/detection/object_detector.h"
#include "core/io/rgbd_image.h"
#include "core/object_segmentation/class_method_table.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/planning/tabletop_planner.h"

namespace graspd {

struct DetectionPlannerConfig {
  SegmentationConfig segmentation;
  AntipodalSamplerConfig antipodal;
  double scene_voxel_m = 0.01;      // the scene as obstacles and for the support plane
  double plane_distance_m = 0.015;  // support plane RANSAC band (depth noise grows with range)
  // Before segmentation each labelled cloud loses the support plane's points
  // (and what lies beyond it) and keeps the foreground: points within this
  // depth band around the median depth of the box's central third, where the
  // detected object is. A box also holds the wall or floor behind the object;
  // 0 keeps every depth.
  double foreground_depth_band_m = 0.25;
  double support_clearance_m = 0.01;  // points closer to the plane are the table
  // Scene points closer than this to an object's points are that object, not an
  // obstacle for its grasps.
  double obstacle_exclusion_m = 0.03;
  // Cylinder and sphere segments are grasped on their fitted surface, sampled
  // this finely (a single view sees only their front half).
  double completion_step_m = 0.004;
  int threads = 2;  // segmentation workers
};

struct DetectionPlanRequest {
  // Only objects of this class get grasps (the most confident detection of
  // it); empty = every detected object.
  std::string target_class;
  Gripper gripper;
  std::optional<Eigen::Vector3d> gravity_C;  // unit, in the camera frame, if known
  std::map<std::string, SegmentationMethod> method_overrides;  // class → method
  std::size_t max_grasps = 16;
  std::size_t max_objects = 16;
};

struct DetectionPlanResult {
  PlanResult plan;  // objects carry label, confidence, image box and method; grasps in C
  std::vector<Detection> detections;  // everything the detector saw, best first
  // Each planned object's segmented points (frame C), parallel to plan.objects.
  std::vector<PointCloud> object_clouds;
};

class DetectionPlanner {
 public:
  DetectionPlanner(const ObjectDetector& detector, const ClassMethodTable& table,
                   DetectionPlannerConfig config = {});

  // INVALID_ARGUMENT naming "rgbd.color" (no colour image), "rgbd.depth" (no
  // valid depth), "target.class_name" (a class the detector does not know),
  // "gripper.<member>"; DEADLINE_EXCEEDED / CANCELLED between stages. A known
  // class that was not detected is OK with no grasps and a reason listing what
  // was seen.
  Result<DetectionPlanResult> Plan(const RgbdImages& images, const DetectionPlanRequest& request,
                                   const StopToken& stop = {}) const;

 private:
  const ObjectDetector& detector_;
  const ClassMethodTable& table_;
  DetectionPlannerConfig config_;
};

}  // namespace graspd
