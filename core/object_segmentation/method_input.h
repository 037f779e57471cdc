#pragma once
// Internal to core/object_segmentation: the labelled cloud as every method
// sees it (finite points, voxel-downsampled, in frame F) and the helpers the
// method units share. Thread-safe (plain data, pure functions).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/object_segmentation/sac_fitting.h"

namespace graspd::internal {

struct MethodInput {
  std::vector<Eigen::Vector3f> points;  // p_FP, finite
  std::vector<Rgb> colors;              // empty, or one per point
  std::string frame_id;
};

// The points `indices` of `input` (colours kept) as an unorganized cloud.
PointCloud SubsetCloud(const MethodInput& input, const std::vector<std::uint32_t>& indices);

// `plane` with its normal flipped, when needed, so that `origin` lies on its
// positive side (a point exactly on the plane keeps the normal).
Plane OrientTowards(const Plane& plane, const Eigen::Vector3d& origin);

// Plane from RANSAC coefficients (a, b, c, d), normalised.
Plane PlaneFromCoefficients(const Eigen::VectorXd& coefficients);

// Indices of `points` whose signed distance to `plane` lies in (low, high].
std::vector<std::uint32_t> PointsInBand(const std::vector<Eigen::Vector3f>& points,
                                        const Plane& plane, double low, double high);

struct PlaneSegment {
  Plane plane;                         // normal towards the sensor
  std::vector<std::uint32_t> inliers;  // ascending
};

// The smaller in-plane standard deviation of points `indices` about their
// mean: how wide the point set is within the plane of `normal` (unit).
double MinorInPlaneStdDev(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<std::uint32_t>& indices, const Eigen::Vector3d& normal);

// The dominant plane of `input` under `constraint` about `axis` (PCL RANSAC
// with config.plane_distance_m, ransac_iterations, seed, max_axis_tilt_deg),
// or std::nullopt with `reason` set when none has config.min_model_inliers,
// or when the best one's inliers are a strip (in-plane minor standard
// deviation below plane_distance_m / 2: a plane crossing another surface).
std::optional<PlaneSegment> FitObjectPlane(const MethodInput& input, PlaneAxisConstraint constraint,
                                           const Eigen::Vector3d& axis,
                                           const SegmentationContext& context,
                                           const SegmentationConfig& config, std::string* reason);

}  // namespace graspd::internal
