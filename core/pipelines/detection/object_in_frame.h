#pragma once
// Internal to core/pipelines/detection: the stages pipeline B applies to a
// detected object in one RGB-D frame before and after segmenting it, shared
// by the single-frame planner (detection_planner.cc) and the model built over
// views (object_model_pipeline.cc), so both segment an object the same way.
// Frame: the camera frame C of the images. Pure functions; thread-safe.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/detection/labelled_cloud.h"
#include "core/io/rgbd_image.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "core/segmentation/support_plane_estimator.h"

namespace graspd::internal {

struct DetectionScene {
  PointCloud organized;  // every pixel, frame C
  PointCloud obstacles;  // downsampled finite points, frame C
  std::optional<SupportPlaneResult> plane;
};

// Back-projects the frame and fits the scene's support plane (RANSAC on the
// downsampled points, within the tilt limit of gravity when given).
DetectionScene PrepareScene(const RgbdImages& images, const DetectionPlannerConfig& config,
                            const std::optional<Eigen::Vector3d>& gravity_C);

// PrepareScene's support plane alone, of a back-projected frame.
std::optional<Plane> ScenePlane(const PointCloud& organized, const DetectionPlannerConfig& config,
                                const std::optional<Eigen::Vector3d>& gravity_C);

struct ObjectInFrame {
  LabelledCloud labelled;  // the detection's box cut from the depth, foreground only
  std::optional<Plane>
      support;  // what it stands on: the plane just below the box, else the scene's
};

// The detection's box cut from `organized` (the back-projected frame). Its
// support is the plane just below the box, else `scene_support()`, called
// only then (the scene's plane costs a RANSAC over the whole frame).
// CutLabelledCloud's errors, naming `field`.
Result<ObjectInFrame> CutObjectInFrame(const PointCloud& organized,
                                       const std::function<std::optional<Plane>()>& scene_support,
                                       const Detection& detection, std::uint32_t id,
                                       const std::optional<Eigen::Vector3d>& gravity_C,
                                       const DetectionPlannerConfig& config,
                                       const std::string& field);

// The segmentation context for objects standing on `support`: "up" from
// gravity when known, else the support's normal.
SegmentationContext ContextFor(const std::optional<Plane>& support,
                               const std::optional<Eigen::Vector3d>& gravity_C);

// The surface grasps are sampled on: cylinders and spheres completed on their
// fitted surface (a single view sees half), other segments as observed.
PointCloud CompletedSurface(const ObjectSegment& segment, const std::optional<Plane>& support,
                            double step_m);

// The scene without the object's own surface (those points are what the hand
// closes on, not obstacles).
PointCloud ObstaclesAround(const PointCloud& scene, const PointCloud& object, float exclusion_m);

}  // namespace graspd::internal
