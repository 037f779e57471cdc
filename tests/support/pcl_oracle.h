#pragma once
// PCL as the oracle for re-implemented algorithms: conversions and the
// textbook pipeline A (voxel grid → SACSegmentation plane → remove →
// EuclideanClusterExtraction → centroid). Include only from tests that link PCL.

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Core>
#include <vector>

#include "core/cloud/point_cloud.h"

namespace graspd::testing {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const std::vector<Eigen::Vector3f>& pts) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->reserve(pts.size());
  for (const auto& p : pts) {
    if (IsFinite(p)) out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return out;
}

inline pcl::PointCloud<pcl::PointXYZ>::Ptr PclVoxel(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in,
                                                    float leaf) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(in);
  vg.setLeafSize(leaf, leaf, leaf);
  vg.filter(*out);
  return out;
}

struct PclPlane {
  Eigen::Vector3d normal;
  double d = 0;
  pcl::PointIndices::Ptr inliers;
};

inline PclPlane PclRansacPlane(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, double threshold) {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(1000);
  seg.setDistanceThreshold(threshold);
  seg.setInputCloud(in);
  PclPlane plane;
  plane.inliers = pcl::make_shared<pcl::PointIndices>();
  pcl::ModelCoefficients coeffs;
  seg.segment(*plane.inliers, coeffs);
  if (coeffs.values.size() == 4) {
    plane.normal = Eigen::Vector3d(coeffs.values[0], coeffs.values[1], coeffs.values[2]);
    plane.d = coeffs.values[3];
  }
  return plane;
}

inline std::vector<pcl::PointIndices> PclClusters(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in,
                                                  double tolerance, int min_size,
                                                  int max_size = 1 << 30) {
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(in);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(max_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(in);
  ec.extract(clusters);
  return clusters;
}

inline double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979323846;
}

}  // namespace graspd::testing
