#pragma once
// The result vocabulary of the planning pipelines A, B and C
// (core/pipelines/tabletop, detection, generative): the objects found, their
// collision boxes, and the ranked grasps, all in the frame F of the input.
// Plain values.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/stage_timing.h"
#include "core/grasp/grasp.h"

namespace graspd {

struct DetectedObject {
  std::uint32_t id = 0;  // 1-based, by decreasing point count
  std::string label = "object";
  float confidence = 1.0f;
  std::optional<ImageBox> image_box;  // organized clouds only
  OrientedBox collision_box;          // support-aligned PCA box in the cloud frame
  Eigen::Vector3d centroid_F = Eigen::Vector3d::Zero();
  std::size_t point_count = 0;  // downsampled points in the cluster
  std::string segmentation = "euclidean_cluster";
  std::string no_grasp_reason;  // non-empty when the rule gave no grasp
};

struct PlanResult {
  std::vector<DetectedObject> objects;
  std::vector<Grasp> grasps;  // ranked, best first
  // With keep_object_points: each object's downsampled points, parallel to `objects`.
  std::vector<std::vector<Eigen::Vector3f>> object_points;
  std::optional<Plane> support_plane;
  std::size_t support_inliers = 0;
  std::size_t input_points = 0;  // finite points in the workspace
  std::size_t downsampled_points = 0;
  std::vector<StageTiming> timings;  // crop, downsample, plane, cluster, boxes, grasps
  double total_ms = 0.0;
  std::string reason;  // why there are no grasps, when there are none
};

}  // namespace graspd
