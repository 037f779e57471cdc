#pragma once
// Internal to the sac_*_fit.cc files (includes PCL): a PCL sample consensus
// model whose generator is reseeded, and the SACSegmentation-like run.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/object_segmentation/sac_fitting.h"

namespace graspd::internal {

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;

inline PclCloud::Ptr ToPclCloud(const std::vector<Eigen::Vector3f>& points) {
  auto cloud = pcl::make_shared<PclCloud>();
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    (*cloud)[i] = pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z());
  }
  return cloud;
}

// PCL seeds a model's Mersenne twister in its constructor (12345, or the
// time); the generator is a protected member, so a subclass reseeds it.
template <typename Model>
class SeededModel : public Model {
 public:
  template <typename... Args>
  explicit SeededModel(std::uint64_t seed, Args&&... args) : Model(std::forward<Args>(args)...) {
    this->rng_alg_.seed(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
  }
  // The model's own constraints (axis, radius limits); protected in PCL.
  bool Valid(const Eigen::VectorXf& coefficients) const { return this->isModelValid(coefficients); }
};

// Refined coefficients that break the model's constraints (a tilt or radius
// limit) are dropped for the unrefined RANSAC ones, which meet them.
template <typename Model>
std::optional<ModelFit> RunSeededRansac(const std::shared_ptr<SeededModel<Model>>& model,
                                        const RansacOptions& options) {
  if (model->getIndices()->size() < model->getSampleSize()) return std::nullopt;
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.distance_m);
  ransac.setMaxIterations(options.max_iterations);
  if (!ransac.computeModel()) return std::nullopt;
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  if (inliers.size() < model->getSampleSize()) return std::nullopt;

  Eigen::VectorXf refined;
  model->optimizeModelCoefficients(inliers, coefficients, refined);
  if (refined.size() == coefficients.size() && refined.allFinite() && model->Valid(refined)) {
    coefficients = refined;
  }
  pcl::Indices final_inliers;
  model->selectWithinDistance(coefficients, options.distance_m, final_inliers);
  ModelFit fit;
  fit.coefficients = coefficients.cast<double>();
  fit.inliers.assign(final_inliers.begin(), final_inliers.end());
  return fit;
}

}  // namespace graspd::internal
