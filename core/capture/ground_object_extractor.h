#pragma once
// Pipeline D's ground plane and object (docs/architecture.md, Pipeline D), world frame W, metres.
//
// Ground: RANSAC (core/segmentation/support_plane_estimator.h) over the whole
// cloud; with up_W the normal must lie within 20° of it and points along it;
// else it points towards the cameras' mean position; with neither, towards the
// side holding the mean of the points off the plane (objects stand on it).
//
// Object: the points higher than max(min_height_above_plane_m,
// plane_distance_m) above the plane (RANSAC's inlier band never counts),
// within focus_radius_m of the capture's focus when there is one (phone
// captures circle the object, so background clutter far from the focus is
// cut), split into Euclidean clusters (cluster_tolerance_m); the object is the
// union of the clusters that reach within axis_radius_m of the vertical (the
// plane's normal) through the focus, or the largest cluster without a focus.
// The focus is the point closest in least squares to every camera's optical
// axis; on the fox capture it lies on the wall behind the protruding head, so
// a distance to the focus point itself would favour small clusters near the
// wall, and a sparse reconstruction splits one object into several clusters.
// Thread-safe.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"

namespace graspd {

struct CaptureFocus {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  double mean_camera_distance_m = 0.0;  // cameras to the focus
};

// std::nullopt for fewer than 2 cameras or (near-)parallel optical axes, or a
// focus behind the cameras' mean viewing direction.
std::optional<CaptureFocus> EstimateCaptureFocus(const std::vector<Pose>& X_WC);

struct GroundPlaneOptions {
  double distance_m = 0.005;  // RANSAC inlier band half-width
  int max_iterations = 500;
  std::uint64_t seed = 42;
};

struct GroundPlane {
  Plane plane_W;  // normal = up
  std::vector<std::uint32_t> inliers;
};

// std::nullopt when RANSAC finds no plane (fewer than 3 points, or none within
// 20° of up_W). Points must be finite.
std::optional<GroundPlane> EstimateGroundPlane(const std::vector<Eigen::Vector3f>& points_W,
                                               const GroundPlaneOptions& options,
                                               const std::optional<Eigen::Vector3d>& up_W,
                                               const std::vector<Pose>& X_WC);

struct ObjectExtractionOptions {
  double min_height_above_plane_m = 0.003;
  double plane_distance_m = 0.005;
  double cluster_tolerance_m = 0.015;
  std::size_t min_cluster_points = 20;
  // Points farther from the focus than this are left out; 0 = 0.75 x the
  // cameras' mean distance to the focus (the object fills the phone's view).
  double focus_radius_m = 0.0;
  // Clusters reaching within this of the vertical through the focus are the
  // object; 0 = 0.25 x the cameras' mean distance to the focus.
  double axis_radius_m = 0.0;
};

struct ExtractedObject {
  std::vector<std::uint32_t> indices;  // into the points, ascending; empty = none
  std::size_t above_plane = 0;         // candidates before clustering
  std::size_t clusters = 0;
  std::size_t object_clusters = 0;  // of which make up the object
  std::string reason;               // why there is no object, when there is none
};

// `candidates`: the indices eligible (e.g. the kNN filter's kept points).
ExtractedObject ExtractObject(const std::vector<Eigen::Vector3f>& points_W,
                              const std::vector<std::uint32_t>& candidates, const Plane& ground_W,
                              const std::optional<CaptureFocus>& focus,
                              const ObjectExtractionOptions& options);

}  // namespace graspd
