#include <pcl/sample_consensus/sac_model_cylinder.h>

#include "core/object_segmentation/sac_fitting.h"
#include "core/object_segmentation/seeded_ransac.h"

namespace graspd::internal {

std::optional<ModelFit> FitCylinderRansac(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<Eigen::Vector3f>& normals,
                                          const RansacOptions& options, RadiusLimits radius,
                                          double normal_distance_weight) {
  if (points.size() < 2 || normals.size() != points.size()) return std::nullopt;
  const PclCloud::Ptr cloud = ToPclCloud(points);
  auto pcl_normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl_normals->resize(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    (*pcl_normals)[i] = pcl::Normal(normals[i].x(), normals[i].y(), normals[i].z());
  }
  using Model = pcl::SampleConsensusModelCylinder<pcl::PointXYZ, pcl::Normal>;
  auto model = std::make_shared<SeededModel<Model>>(options.seed, cloud);
  model->setInputNormals(pcl_normals);
  model->setNormalDistanceWeight(normal_distance_weight);
  model->setRadiusLimits(radius.min_m, radius.max_m);
  return RunSeededRansac(model, options);
}

}  // namespace graspd::internal
