#include "core/object_segmentation/method_input.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace graspd::internal {

PointCloud SubsetCloud(const MethodInput& input, const std::vector<std::uint32_t>& indices) {
  PointCloud out;
  out.frame_id = input.frame_id;
  out.points.reserve(indices.size());
  const bool colored = !input.colors.empty();
  if (colored) out.colors.reserve(indices.size());
  for (const std::uint32_t i : indices) {
    out.points.push_back(input.points[i]);
    if (colored) out.colors.push_back(input.colors[i]);
  }
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  return out;
}

Plane OrientTowards(const Plane& plane, const Eigen::Vector3d& origin) {
  if (plane.SignedDistance(origin) >= 0.0) return plane;
  return Plane{-plane.normal, -plane.d};
}

Plane PlaneFromCoefficients(const Eigen::VectorXd& coefficients) {
  const Eigen::Vector3d n = coefficients.head<3>();
  const double norm = n.norm();
  return Plane{n / norm, coefficients[3] / norm};
}

std::vector<std::uint32_t> PointsInBand(const std::vector<Eigen::Vector3f>& points,
                                        const Plane& plane, double low, double high) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s = plane.SignedDistance(points[i].cast<double>());
    if (s > low && s <= high) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

double MinorInPlaneStdDev(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<std::uint32_t>& indices,
                          const Eigen::Vector3d& normal) {
  if (indices.size() < 3) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const std::uint32_t i : indices) mean += points[i].cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const std::uint32_t i : indices) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(indices.size());
  const Eigen::Matrix3d in_plane = Eigen::Matrix3d::Identity() - normal * normal.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(in_plane * covariance * in_plane,
                                                              Eigen::EigenvaluesOnly);
  // Ascending: ~0 along the normal, then the minor and major in-plane spreads.
  return std::sqrt(std::max(0.0, solver.eigenvalues()[1]));
}

std::optional<PlaneSegment> FitObjectPlane(const MethodInput& input, PlaneAxisConstraint constraint,
                                           const Eigen::Vector3d& axis,
                                           const SegmentationContext& context,
                                           const SegmentationConfig& config, std::string* reason) {
  PlaneFitOptions options;
  options.ransac = {config.plane_distance_m, config.ransac_iterations, config.seed};
  options.constraint = constraint;
  options.axis = axis;
  options.max_tilt_deg = config.max_axis_tilt_deg;
  const std::string what = constraint == PlaneAxisConstraint::kNone ? "plane"
                           : constraint == PlaneAxisConstraint::kNormalAlongAxis
                               ? "horizontal plane"
                               : "vertical plane";
  const auto min_inliers = static_cast<std::size_t>(config.min_model_inliers);
  if (input.points.size() < min_inliers) {
    *reason = "no " + what + ": " + std::to_string(input.points.size()) + " points, fewer than " +
              std::to_string(min_inliers);
    return std::nullopt;
  }
  std::optional<ModelFit> fit = FitPlaneRansac(input.points, options);
  if (!fit || fit->inliers.size() < min_inliers) {
    *reason = "no " + what + " with at least " + std::to_string(min_inliers) + " inliers";
    return std::nullopt;
  }
  const Plane plane =
      OrientTowards(PlaneFromCoefficients(fit->coefficients), context.sensor_origin_F);
  // Three nearly collinear samples give a plane of any tilt through another
  // surface; its inliers are then a strip one band wide, not a plane.
  if (MinorInPlaneStdDev(input.points, fit->inliers, plane.normal) <
      0.5 * config.plane_distance_m) {
    *reason = "no " + what + ": the best candidate only crosses another surface";
    return std::nullopt;
  }
  return PlaneSegment{plane, std::move(fit->inliers)};
}

}  // namespace graspd::internal
