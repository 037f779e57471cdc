#pragma once
// Internal to core/object_segmentation: surface normals by PCL's
// NormalEstimation (PCA of the neighbours within a radius, kd-tree search),
// flipped towards the viewpoint. Thread-safe (PCL objects are local).

#include <vector>

#include <Eigen/Core>

namespace graspd::internal {

struct EstimatedNormals {
  std::vector<Eigen::Vector3f> normals;  // unit; NaN where fewer than 3 neighbours
  std::vector<float> curvature;          // surface variation λ0 / (λ0 + λ1 + λ2); NaN likewise
};

// Precondition: finite points, radius_m > 0.
EstimatedNormals EstimateNormals(const std::vector<Eigen::Vector3f>& points, double radius_m,
                                 const Eigen::Vector3d& viewpoint);

}  // namespace graspd::internal
