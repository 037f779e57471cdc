#include "core/registration/icp_matcher.h"

#include <cmath>
#include <exception>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include "core/common/check.h"

namespace graspd::internal {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr ToPcl(const std::vector<Eigen::Vector3f>& points) {
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    (*cloud)[i].getVector3fMap() = points[i];
  }
  return cloud;
}

}  // namespace

struct IcpMatcher::Impl {
  Cloud::Ptr model;
  Cloud::Ptr view;
  std::vector<Eigen::Vector3f> view_points;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr model_tree;
  std::unique_ptr<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>> icp;
};

IcpMatcher::IcpMatcher(const std::vector<Eigen::Vector3f>& model_W,
                       const std::vector<Eigen::Vector3f>& view_W, bool use_gicp)
    : impl_(std::make_unique<Impl>()) {
  GRASPD_CHECK(!model_W.empty() && !view_W.empty());
  impl_->model = ToPcl(model_W);
  const std::size_t stride = (view_W.size() + kMaxSourcePoints - 1) / kMaxSourcePoints;
  for (std::size_t i = 0; i < view_W.size(); i += stride) impl_->view_points.push_back(view_W[i]);
  impl_->view = ToPcl(impl_->view_points);
  impl_->model_tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  impl_->model_tree->setInputCloud(impl_->model);
  if (use_gicp) {
    impl_->icp =
        std::make_unique<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  } else {
    impl_->icp = std::make_unique<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  }
  impl_->icp->setInputTarget(impl_->model);
  impl_->icp->setSearchMethodTarget(impl_->model_tree, /*force_no_recompute=*/true);
  impl_->icp->setInputSource(impl_->view);
  // Converged once a step moves less than 0.1 mm (squared) and turns less
  // than ~0.01 degree.
  impl_->icp->setTransformationEpsilon(1e-8);
}

IcpMatcher::~IcpMatcher() = default;

Eigen::Isometry3d IcpMatcher::Refine(const Eigen::Isometry3d& guess, double max_correspondence_m,
                                     int iterations) {
  if (Score(guess, max_correspondence_m).inliers < 3) return guess;
  auto& icp = *impl_->icp;
  icp.setMaxCorrespondenceDistance(max_correspondence_m);
  icp.setMaximumIterations(iterations);
  Cloud aligned;
  try {
    icp.align(aligned, guess.matrix().cast<float>());
  } catch (const std::exception&) {
    return guess;  // PCL throws on degenerate input; keep what we had
  }
  const Eigen::Matrix4d T = icp.getFinalTransformation().cast<double>();
  if (!T.allFinite()) return guess;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Re-orthonormalize: the float product of many steps drifts slightly.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(T.topLeftCorner<3, 3>(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  X.linear() = svd.matrixU() * svd.matrixV().transpose();
  X.translation() = T.topRightCorner<3, 1>();
  if (X.linear().determinant() < 0.0) return guess;
  return X;
}

AlignmentScore IcpMatcher::Score(const Eigen::Isometry3d& X, double max_distance_m) const {
  AlignmentScore score;
  const float max_sq = static_cast<float>(max_distance_m * max_distance_m);
  const float nearby_sq = 9.0f * max_sq;
  const Eigen::Matrix3f R = X.linear().cast<float>();
  const Eigen::Vector3f t = X.translation().cast<float>();
  std::vector<int> index(1);
  std::vector<float> distance_sq(1);
  double sum_sq = 0.0;
  pcl::PointXYZ query;
  for (const Eigen::Vector3f& p : impl_->view_points) {
    query.getVector3fMap() = R * p + t;
    if (impl_->model_tree->nearestKSearch(query, 1, index, distance_sq) < 1) continue;
    if (distance_sq[0] > nearby_sq) continue;
    ++score.nearby;
    if (distance_sq[0] > max_sq) continue;
    ++score.inliers;
    sum_sq += distance_sq[0];
  }
  score.overlap =
      static_cast<double>(score.inliers) / static_cast<double>(impl_->view_points.size());
  score.fitness_m =
      score.inliers > 0 ? std::sqrt(sum_sq / static_cast<double>(score.inliers)) : 0.0;
  return score;
}

}  // namespace graspd::internal
