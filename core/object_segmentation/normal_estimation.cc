#include "core/object_segmentation/normal_estimation.h"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "core/object_segmentation/seeded_ransac.h"

namespace graspd::internal {

EstimatedNormals EstimateNormals(const std::vector<Eigen::Vector3f>& points, double radius_m,
                                 const Eigen::Vector3d& viewpoint) {
  EstimatedNormals out;
  if (points.empty()) return out;
  const PclCloud::Ptr cloud = ToPclCloud(points);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(radius_m);
  estimation.setViewPoint(static_cast<float>(viewpoint.x()), static_cast<float>(viewpoint.y()),
                          static_cast<float>(viewpoint.z()));
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  out.normals.reserve(normals.size());
  out.curvature.reserve(normals.size());
  for (const pcl::Normal& n : normals) {
    out.normals.emplace_back(n.normal_x, n.normal_y, n.normal_z);
    out.curvature.push_back(n.curvature);
  }
  return out;
}

}  // namespace graspd::internal
