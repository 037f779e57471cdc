#include "core/object_segmentation/sphere_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentSphere(const MethodInput& input, const SegmentationContext& /*context*/,
                            const SegmentationConfig& config) {
  ObjectSegment out;
  const auto min_inliers = static_cast<std::size_t>(config.min_model_inliers);
  if (input.points.size() < min_inliers) {
    out.reason = "no sphere: " + std::to_string(input.points.size()) + " points, fewer than " +
                 std::to_string(min_inliers);
    return out;
  }
  const std::optional<ModelFit> fit = FitSphereRansac(
      input.points, {config.sphere_distance_m, config.ransac_iterations, config.seed},
      {config.min_radius_m, config.max_radius_m});
  if (!fit || fit->inliers.size() < min_inliers) {
    out.reason = "no sphere of radius " + std::to_string(config.min_radius_m) + "–" +
                 std::to_string(config.max_radius_m) + " m with at least " +
                 std::to_string(min_inliers) + " inliers";
    return out;
  }
  out.sphere = SphereModel{fit->coefficients.head<3>(), fit->coefficients[3]};
  out.points = SubsetCloud(input, fit->inliers);
  return out;
}

}  // namespace graspd::internal
