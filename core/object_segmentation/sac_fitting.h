#pragma once
// Internal to core/object_segmentation: PCL's RANSAC models (plane, plane
// perpendicular / parallel to an axis, cylinder from normals, sphere) behind a
// PCL-free interface, so the method units compile without PCL headers.
// Each call runs pcl::RandomSampleConsensus on its own model whose generator
// is seeded from `seed` (PCL seeds every model with 12345 or the time of day;
// we reseed it), then refines the coefficients on the inliers and reselects
// the inliers, as pcl::SACSegmentation does with setOptimizeCoefficients.
// Deterministic for a given input and seed; thread-safe (no shared state).

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace graspd::internal {

struct ModelFit {
  Eigen::VectorXd coefficients;        // PCL's layout for the model type
  std::vector<std::uint32_t> inliers;  // ascending indices into the points
};

struct RansacOptions {
  double distance_m = 0.01;
  int max_iterations = 1000;
  std::uint64_t seed = 42;
};

enum class PlaneAxisConstraint {
  kNone,
  kNormalAlongAxis,   // SACMODEL_PERPENDICULAR_PLANE: the plane is perpendicular to the axis
  kNormalAcrossAxis,  // SACMODEL_PARALLEL_PLANE: the plane contains the axis direction
};

struct PlaneFitOptions {
  RansacOptions ransac;
  PlaneAxisConstraint constraint = PlaneAxisConstraint::kNone;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit; with a constraint
  double max_tilt_deg = 15.0;
};

// Coefficients (a, b, c, d): a x + b y + c z + d = 0. std::nullopt when there
// are fewer than 3 points or no plane meets the constraint.
std::optional<ModelFit> FitPlaneRansac(const std::vector<Eigen::Vector3f>& points,
                                       const PlaneFitOptions& options);

struct RadiusLimits {
  double min_m = 0.0, max_m = 1.0;
};

// SACMODEL_CYLINDER (as SACSegmentationFromNormals): coefficients (point on
// axis x y z, axis direction x y z, radius). `normals` one per point, finite.
std::optional<ModelFit> FitCylinderRansac(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<Eigen::Vector3f>& normals,
                                          const RansacOptions& options, RadiusLimits radius,
                                          double normal_distance_weight);

// SACMODEL_SPHERE: coefficients (centre x y z, radius).
std::optional<ModelFit> FitSphereRansac(const std::vector<Eigen::Vector3f>& points,
                                        const RansacOptions& options, RadiusLimits radius);

}  // namespace graspd::internal
