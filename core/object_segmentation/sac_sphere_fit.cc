#include <pcl/sample_consensus/sac_model_sphere.h>

#include "core/object_segmentation/sac_fitting.h"
#include "core/object_segmentation/seeded_ransac.h"

namespace graspd::internal {

std::optional<ModelFit> FitSphereRansac(const std::vector<Eigen::Vector3f>& points,
                                        const RansacOptions& options, RadiusLimits radius) {
  if (points.size() < 4) return std::nullopt;
  using Model = pcl::SampleConsensusModelSphere<pcl::PointXYZ>;
  auto model = std::make_shared<SeededModel<Model>>(options.seed, ToPclCloud(points));
  model->setRadiusLimits(radius.min_m, radius.max_m);
  return RunSeededRansac(model, options);
}

}  // namespace graspd::internal
