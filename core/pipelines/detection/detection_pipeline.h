#pragma once
// Pipeline B. Single frame (DetectionPlanner, docs/architecture.md, Pipeline B)
// on one registered RGB-D frame: detect
// objects in the colour image, cut each detection's box out of the depth into
// a labelled cloud, segment every object with its class's method (in
// parallel), fit its collision box, and sample antipodal grasps on it against
// the whole scene and the support plane. Frame: the camera frame C of the
// images (x right, y down, z forward; metres). Thread-safe: Plan may run
// concurrently (the detector serialises its forward pass; everything else is
// per call). Holds references to the detector and the table, which must
// outlive it.
// Over time (ObjectModelPipeline, the BuildObjectModel call): each view of
// the target (its detection in an RGB-D frame, segmented exactly as the single
// frame segments a target, or its points already cut out) is brought into the
// world frame W by its camera pose and registered into one model; every view
// answers with the model's status, its PCA box and antipodal grasps on it in W.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/common/result.h"
#include "core/common/stop_token.h"
#include "core/detection/object_detector.h"
#include "core/grasp/plan_result.h"
#include "core/io/rgbd_image.h"
#include "core/object_segmentation/class_method_table.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/registration/object_model_builder.h"

namespace graspd {

struct DetectionPlannerConfig {
  SegmentationConfig segmentation;
  AntipodalSamplerConfig antipodal;
  double scene_voxel_m = 0.01;      // the scene as obstacles and for the support plane
  double plane_distance_m = 0.015;  // support plane RANSAC band (depth noise grows with range)
  // With gravity: the largest tilt of a support plane from level, for the
  // scene's plane and each object's local support alike (as pipeline A's
  // TabletopPlannerConfig::plane_max_tilt_deg).
  double plane_max_tilt_deg = 20.0;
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

struct ObjectModelViewResult {
  bool seen = false;         // false: no update (reason says why)
  std::string reason;        // not seen, or the builder's reason for a rejection
  std::string segmentation;  // the method that cut an RGB-D view's target
  std::optional<ModelUpdate> update;
  std::optional<OrientedBox> box_W;  // the model's box after the last accepted update
  std::size_t views_in_model = 0;
  std::size_t model_points = 0;
  std::vector<Grasp> grasps_W;  // ranked, at most max_grasps
};

// Not thread-safe: one pipeline per BuildObjectModel stream.
class ObjectModelPipeline {
 public:
  // Preconditions: configs valid (ValidateObjectModelConfig, ValidateGripper).
  ObjectModelPipeline(ObjectModelConfig model, DetectionPlannerConfig detection, Gripper gripper,
                      std::size_t max_grasps);

  // The target's points (frame C) in an RGB-D frame where it was detected:
  // the box cut from the depth, the support plane below it and the far
  // background dropped, then `method` with the single frame's segmentation
  // context. Errors of CutLabelledCloud / SegmentObject naming `field`.
  Result<ObjectSegment> SegmentTarget(const RgbdImages& images, const Detection& target,
                                      SegmentationMethod method, const std::string& field) const;

  // Adds the object's points seen from X_WC (points p_CP, frame C). Fewer than
  // 10 finite points: not seen, the model unchanged. Errors: the builder's
  // INVALID_ARGUMENT naming `field`.
  Result<ObjectModelViewResult> AddView(const PointCloud& object_C, const Pose& X_WC,
                                        const std::string& field);

 private:
  DetectionPlannerConfig detection_;
  Gripper gripper_;
  std::size_t max_grasps_;
  ObjectModelBuilder builder_;
  std::optional<OrientedBox> box_W_;
  std::size_t views_in_model_ = 0;
};

}  // namespace graspd
