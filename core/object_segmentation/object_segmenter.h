#pragma once
// Pipeline B's class-aware segmentation (docs/architecture.md, Pipeline B): a labelled cloud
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
  kPlanar,                    // (1) the dominant plane's inliers
  kVerticalPlanarWithHandle,  // (2) vertical plane + handle: non-inliers between the
                              //     plane and the sensor, closer than 10 cm to it
  kHorizontalPlanar,          // (3) the dominant plane normal to the up axis
  kTabletop,                  // (4) points between the sensor and the supporting plane
  kCylinder,                  // (5) RANSAC cylinder inliers
  kSphere,                    // (6) RANSAC sphere inliers
  kRegionGrowing,             // (7) smoothness region growing, largest region
  kNone,                      // (8) the labelled cloud as it is (finite points)
};

// "planar", "vertical_planar_handle", "horizontal_planar", "tabletop",
// "cylinder", "sphere", "region_growing", "none".
const char* SegmentationMethodName(SegmentationMethod method);
std::optional<SegmentationMethod> ParseSegmentationMethod(std::string_view name);

struct SegmentationContext {
  Eigen::Vector3d sensor_origin_F = Eigen::Vector3d::Zero();
  // "Up" (against gravity) in F, when known (any length; normalised): the
  // horizontal / vertical constraints of methods 2 and 3, and method 4's
  // support fit when support_plane_F is absent. Without it those constraints
  // are skipped (the dominant plane of any orientation).
  std::optional<Eigen::Vector3d> up_F;
  // The scene's support plane (table), when already estimated on the whole
  // scene: method 4's support, and dropped before methods 5–7.
  std::optional<Plane> support_plane_F;
};

// Defaults suit objects 0.5–3 m from an RGB-D camera. Lengths in metres,
// angles in degrees.
struct SegmentationConfig {
  double voxel_size_m = 0.004;          // each labelled cloud is downsampled first; 0 = off
  double plane_distance_m = 0.01;       // RANSAC inlier band for planes
  double max_axis_tilt_deg = 15.0;      // "vertical" / "horizontal" tolerance
  double handle_max_distance_m = 0.10;  // method 2: handle points closer than this to the plane
  double handle_min_distance_m = 0.01;  // and farther than this (not the plane itself)
  double handle_cluster_tolerance_m = 0.02;  // method 2: the handle is the largest cluster
  int min_handle_points = 10;                //   of candidates with at least this many points
  double cylinder_distance_m = 0.01;
  double sphere_distance_m = 0.01;
  double min_radius_m = 0.01, max_radius_m = 0.25;  // cylinders and spheres
  double normal_radius_m = 0.02;                    // normals for cylinder / region growing
  double normal_distance_weight = 0.1;              // cylinder: weight of the normals' angle
  double region_smoothness_deg = 8.0;
  double region_curvature = 1.0;
  int region_neighbours = 30;  // k of the region-growing neighbourhood
  int min_region_points = 30;
  int min_model_inliers = 20;  // fewer plane / cylinder / sphere inliers = no fit
  int ransac_iterations = 1000;
  double support_clearance_m = 0.01;  // method 4: points closer to the plane are table
  // Methods 5–7: with context.support_plane_F, the points within
  // support_clearance_m of it or behind it (away from the sensor) are dropped
  // first, so the table in a detection box is neither a model nor a region.
  bool drop_support_points = true;
  std::uint64_t seed = 42;  // RANSAC sampling (PCL's models, reseeded per call)
};

// INVALID_ARGUMENT naming "segmentation.<key>" for a non-finite, negative or
// inconsistent value (min_radius_m > max_radius_m, handle_min_distance_m >=
// handle_max_distance_m, non-positive distances, counts < 1).
MaybeError ValidateSegmentationConfig(const SegmentationConfig& config);

struct CylinderModel {
  Eigen::Vector3d point_on_axis_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();  // unit
  double radius_m = 0.0;
};

struct SphereModel {
  Eigen::Vector3d center_F = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

// Plane normals point towards context.sensor_origin_F.
struct ObjectSegment {
  SegmentationMethod method = SegmentationMethod::kNone;
  // The object's points (unorganized, frame F, colours kept when the labelled
  // cloud had them): voxel centroids for methods 1–7, the finite input points
  // for kNone. Method 2: the plane's inliers and the handle.
  PointCloud points;
  PointCloud handle;           // method 2 only: the handle's points
  std::optional<Plane> plane;  // methods 1–4: the fitted (or given support) plane
  std::optional<CylinderModel> cylinder;
  std::optional<SphereModel> sphere;
  std::size_t input_points = 0;      // finite points of the labelled cloud
  std::size_t segmented_points = 0;  // points the method ran on (after voxel / support drop)
  double ms = 0.0;                   // wall time of this segmentation
  std::string reason;                // why `points` (or `handle`) is empty, when it is
};

// Segments one labelled cloud (frame F) by `method`. Every method but kNone
// runs on the finite points after a voxel grid of config.voxel_size_m
// (centroids, as pcl::VoxelGrid); methods 5–7 first drop the support plane's
// points (SegmentationConfig::drop_support_points). Planes: method 1 fits the
// dominant plane; 2 and 3 constrain it to vertical / horizontal about up_F
// (the dominant plane without up_F); 4 uses support_plane_F, else the
// dominant horizontal plane (with up_F), else the dominant plane. A plane
// whose inliers are only a strip one band wide (RANSAC through another
// surface) is no plane. RANSAC is PCL's (sample consensus models +
// RandomSampleConsensus, as pcl::SACSegmentation with optimised
// coefficients) with each model's generator reseeded from config.seed, so a
// result depends only on the input, never on the thread or earlier calls.
//
// A model that does not fit (no cylinder within the radius bounds, no plane)
// is not an error: `points` is empty and `reason` says why. INVALID_ARGUMENT
// naming `field` for an inconsistent cloud (`field`.method for a method value
// outside the enum), "segmentation.<key>" for a bad config,
// "segmentation_context.<key>" for a non-finite sensor origin or a non-finite
// or zero up_F / support plane normal (non-unit ones are normalised). Never
// throws: an exception inside PCL becomes kInternal naming `field`.
// Thread-safe; typically 1–10 ms for a 2–5k-point box crop.
Result<ObjectSegment> SegmentObject(const PointCloud& labelled_cloud, SegmentationMethod method,
                                    const SegmentationContext& context,
                                    const SegmentationConfig& config,
                                    const std::string& field = "object");

}  // namespace graspd
