#pragma once
// Pipeline B's class-aware segmentation (DESIGN.md §1 B): a labelled cloud
// (the points inside one detection box) is reduced to the object's points by
// one of eight methods chosen by its class. Each method is its own unit in
// this folder; SegmentObject dispatches. Frames: everything in the cloud's
// frame F (the camera frame for RGB-D input). Thread-safe (pure functions;
// PCL objects are local to each call).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

enum class SegmentationMethod {
  kPlanar,                     // (1) the dominant plane's inliers
  kVerticalPlanarWithHandle,   // (2) vertical plane + handle: non-inliers between the
                               //     plane and the sensor, closer than 10 cm to it
  kHorizontalPlanar,           // (3) the dominant plane normal to the up axis
  kTabletop,                   // (4) points between the sensor and the supporting plane
  kCylinder,                   // (5) RANSAC cylinder inliers
  kSphere,                     // (6) RANSAC sphere inliers
  kRegionGrowing,              // (7) smoothness region growing, largest region
  kNone,                       // (8) the labelled cloud as it is (finite points)
};

// "planar", "vertical_planar_handle", "horizontal_planar", "tabletop",
// "cylinder", "sphere", "region_growing", "none".
const char* SegmentationMethodName(SegmentationMethod method);
std::optional<SegmentationMethod> ParseSegmentationMethod(std::string_view name);

struct SegmentationContext {
  Eigen::Vector3d sensor_origin_F = Eigen::Vector3d::Zero();
  // Unit "up" (against gravity) in F, when known; horizontal / vertical tests
  // and the tabletop method use it. Without it, the tabletop method falls back
  // to support_plane_F and the horizontal / vertical tests are skipped.
  std::optional<Eigen::Vector3d> up_F;
  // The scene's support plane (table), when already estimated on the whole scene.
  std::optional<Plane> support_plane_F;
};

// Defaults suit objects 0.5–3 m from an RGB-D camera.
struct SegmentationConfig {
  double voxel_size_m = 0.004;         // each labelled cloud is downsampled first; 0 = off
  double plane_distance_m = 0.01;      // RANSAC inlier band for planes
  double max_axis_tilt_deg = 15.0;     // "vertical" / "horizontal" tolerance
  double handle_max_distance_m = 0.10;  // method 2: handle points closer than this to the plane
  double handle_min_distance_m = 0.01;  // and farther than this (not the plane itself)
  double cylinder_distance_m = 0.01;
  double min_radius_m = 0.01, max_radius_m = 0.25;  // cylinders and spheres
  double normal_radius_m = 0.02;                    // normals for cylinder / region growing
  double region_smoothness_deg = 8.0;
  double region_curvature = 1.0;
  int min_region_points = 30;
  int ransac_iterations = 1000;
  double support_clearance_m = 0.01;  // method 4: points closer to the plane are table
  std::uint64_t seed = 42;
};

struct CylinderModel {
  Eigen::Vector3d point_on_axis_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();  // unit
  double radius_m = 0.0;
};

struct SphereModel {
  Eigen::Vector3d center_F = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

struct ObjectSegment {
  SegmentationMethod method = SegmentationMethod::kNone;
  PointCloud points;                   // the object's points (unorganized, frame F)
  PointCloud handle;                   // method 2 only: the handle's points
  std::optional<Plane> plane;          // methods 1–4 when a plane was fitted
  std::optional<CylinderModel> cylinder;
  std::optional<SphereModel> sphere;
  std::size_t input_points = 0;        // finite points of the labelled cloud
  double ms = 0.0;                     // wall time of this segmentation
  std::string reason;                  // why `points` is empty, when it is
};

// A model that does not fit (no cylinder within the radius bounds, no plane)
// is not an error: `points` is empty and `reason` says why. INVALID_ARGUMENT
// naming `field` for an inconsistent cloud or a config no method can run with.
Result<ObjectSegment> SegmentObject(const PointCloud& labelled_cloud, SegmentationMethod method,
                                    const SegmentationContext& context,
                                    const SegmentationConfig& config,
                                    const std::string& field = "object");

}  // namespace graspd
