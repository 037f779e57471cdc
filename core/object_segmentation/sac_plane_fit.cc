#include <pcl/sample_consensus/sac_model_parallel_plane.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <numbers>

#include "core/object_segmentation/sac_fitting.h"
#include "core/object_segmentation/seeded_ransac.h"

namespace graspd::internal {
namespace {

template <typename Model>
std::optional<ModelFit> FitConstrained(const PclCloud::Ptr& cloud, const PlaneFitOptions& options) {
  auto model = std::make_shared<SeededModel<Model>>(options.ransac.seed, cloud);
  model->setAxis(options.axis.cast<float>());
  model->setEpsAngle(options.max_tilt_deg * std::numbers::pi / 180.0);
  return RunSeededRansac(model, options.ransac);
}

}  // namespace

std::optional<ModelFit> FitPlaneRansac(const std::vector<Eigen::Vector3f>& points,
                                       const PlaneFitOptions& options) {
  if (points.size() < 3) return std::nullopt;
  const PclCloud::Ptr cloud = ToPclCloud(points);
  switch (options.constraint) {
    case PlaneAxisConstraint::kNone: {
      auto model = std::make_shared<SeededModel<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>>(
          options.ransac.seed, cloud);
      return RunSeededRansac(model, options.ransac);
    }
    case PlaneAxisConstraint::kNormalAlongAxis:
      return FitConstrained<pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>>(cloud,
                                                                                        options);
    case PlaneAxisConstraint::kNormalAcrossAxis:
      return FitConstrained<pcl::SampleConsensusModelParallelPlane<pcl::PointXYZ>>(cloud, options);
  }
  return std::nullopt;
}

}  // namespace graspd::internal
