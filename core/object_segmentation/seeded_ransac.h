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

// RANSAC whose coefficient buffer is allocated here, before computeModel:
// PCL then copies into it instead of reallocating, so no Eigen buffer
// allocated inside the prebuilt PCL library is freed by graspd's code. (Under
// a sanitizer Eigen switches its own allocator to a "handmade" aligned one,
// which cannot free plain-malloc'd PCL buffers; in normal builds both agree.)
class SizedRansac : public pcl::RandomSampleConsensus<pcl::PointXYZ> {
 public:
  SizedRansac(const pcl::SampleConsensusModel<pcl::PointXYZ>::Ptr& model, double threshold)
      : pcl::RandomSampleConsensus<pcl::PointXYZ>(model, threshold) {
    model_coefficients_.setZero(static_cast<Eigen::Index>(model->getModelSize()));
  }
};

// Refined coefficients that break the model's constraints (a tilt or radius
// limit) are dropped for the unrefined RANSAC ones, which meet them.
template <typename Model>
std::optional<ModelFit> RunSeededRansac(const std::shared_ptr<SeededModel<Model>>& model,
                                        const RansacOptions& options) {
  if (model->getIndices()->size() < model->getSampleSize()) return std::nullopt;
  SizedRansac ransac(model, options.distance_m);
  ransac.setMaxIterations(options.max_iterations);
  if (!ransac.computeModel()) return std::nullopt;
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  if (inliers.size() < model->getSampleSize()) return std::nullopt;

  Eigen::VectorXf refined = Eigen::VectorXf::Zero(coefficients.size());  // see SizedRansac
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
