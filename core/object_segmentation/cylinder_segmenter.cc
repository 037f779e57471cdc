#include "core/object_segmentation/cylinder_segmenter.h"

#include "core/mesh/point_kd_tree.h"
#include "core/mesh/surface_normals.h"

namespace graspd::internal {
namespace {

CylinderModel ToCylinder(const Eigen::VectorXd& c, const std::vector<Eigen::Vector3f>& points,
                         const std::vector<std::uint32_t>& inliers) {
  CylinderModel model;
  model.axis_F = c.segment<3>(3).normalized();
  model.radius_m = c[6];
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const std::uint32_t i : inliers) centroid += points[i].cast<double>();
  centroid /= static_cast<double>(inliers.size());
  const Eigen::Vector3d on_axis = c.head<3>();
  model.point_on_axis_F = on_axis + model.axis_F * model.axis_F.dot(centroid - on_axis);
  return model;
}

}  // namespace

ObjectSegment SegmentCylinder(const MethodInput& input, const SegmentationContext& context,
                              const SegmentationConfig& config) {
  ObjectSegment out;
  const PointKdTree tree(input.points);
  const std::vector<Eigen::Vector3f> estimated = EstimateSurfaceNormals(
      tree, input.points, config.normal_radius_m,
      {context.sensor_origin_F.cast<float>(), /*away_from_reference=*/false});
  // The cylinder model needs a normal at every point it samples.
  std::vector<std::uint32_t> with_normal;
  std::vector<Eigen::Vector3f> points, normals;
  for (std::size_t i = 0; i < input.points.size(); ++i) {
    if (!HasNormal(estimated[i])) continue;
    with_normal.push_back(static_cast<std::uint32_t>(i));
    points.push_back(input.points[i]);
    normals.push_back(estimated[i]);
  }
  const auto min_inliers = static_cast<std::size_t>(config.min_model_inliers);
  if (points.size() < min_inliers) {
    out.reason = "no cylinder: " + std::to_string(points.size()) +
                 " points with normals, fewer than " + std::to_string(min_inliers);
    return out;
  }
  const std::optional<ModelFit> fit = FitCylinderRansac(
      points, normals, {config.cylinder_distance_m, config.ransac_iterations, config.seed},
      {config.min_radius_m, config.max_radius_m}, config.normal_distance_weight);
  if (!fit || fit->inliers.size() < min_inliers) {
    out.reason = "no cylinder of radius " + std::to_string(config.min_radius_m) + "–" +
                 std::to_string(config.max_radius_m) + " m with at least " +
                 std::to_string(min_inliers) + " inliers";
    return out;
  }
  out.cylinder = ToCylinder(fit->coefficients, points, fit->inliers);
  std::vector<std::uint32_t> inliers;
  inliers.reserve(fit->inliers.size());
  for (const std::uint32_t i : fit->inliers) inliers.push_back(with_normal[i]);
  out.points = SubsetCloud(input, inliers);
  return out;
}

}  // namespace graspd::internal
