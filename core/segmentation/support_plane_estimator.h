#pragma once
// RANSAC support-plane estimation (the table under the objects), optionally
// constrained to planes whose normal lies within a tilt of the gravity axis.
// Hypotheses are scored on a fixed random subset (preemptive RANSAC), the best
// is re-scored on all points and refined by least squares (PCA of its
// inliers). Deterministic for a given seed. Thread-safe.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/geometry.h"
#include "core/segmentation/sampled_points.h"

namespace graspd {

struct SupportPlaneConfig {
  double distance_threshold_m = 0.01;      // inlier band half-width
  int max_iterations = 500;                // upper bound; stops early at `confidence`
  double confidence = 0.999;               // of having drawn one all-inlier sample
  int scoring_subset = 1024;               // points scored per hypothesis
  int refine_iterations = 2;               // least-squares passes on the inliers
  std::optional<Eigen::Vector3d> gravity;  // unit gravity direction in the cloud frame
  double max_tilt_deg = 20.0;              // with gravity: allowed normal deviation
  std::uint64_t seed = 42;
};

struct SupportPlaneResult {
  Plane plane;                         // normal towards `viewpoint` (or against gravity)
  std::vector<std::uint32_t> inliers;  // indices into the input points
};

// std::nullopt when fewer than 3 points, or no hypothesis (meeting the
// gravity constraint) has at least 3 inliers. `viewpoint` orients the normal
// when no gravity is given.
std::optional<SupportPlaneResult> EstimateSupportPlane(const SampledPoints& points,
                                                       const SupportPlaneConfig& config,
                                                       const Eigen::Vector3d& viewpoint);

// Least-squares plane through `indices` of `points` (normal = smallest
// principal axis); std::nullopt for fewer than 3 or collinear points.
std::optional<Plane> FitPlaneLeastSquares(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<std::uint32_t>& indices);

}  // namespace graspd
