#pragma once
// The GPD tutorial clouds made ready for the antipodal sampler (tests and
// bench/antipodal_bench.cc): table_mug.pcd is split into the table plane and
// the mug (the largest cluster above it); krylon.pcd is a complete spray-can
// model with no table.

#include <optional>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/segmentation/euclidean_clusterer.h"
#include "core/segmentation/support_plane_estimator.h"
#include "core/segmentation/workspace_crop.h"

namespace graspd::testing {

struct TabletopObject {
  PointCloud object;  // the object's points
  Plane table;        // normal up, towards the sensor
  bool found = false;
};

// Plane by RANSAC (1 cm), then the largest 1 cm cluster of the points between
// 1 cm and 30 cm above it.
inline TabletopObject SegmentTabletopObject(const PointCloud& scene,
                                            const Eigen::Vector3d& sensor_F) {
  TabletopObject out;
  const SampledPoints points = CropToWorkspace(scene, std::nullopt);
  SupportPlaneConfig plane_config;
  const auto plane = EstimateSupportPlane(points, plane_config, sensor_F);
  if (!plane) return out;
  out.table = plane->plane;
  std::vector<Eigen::Vector3f> above;
  for (const auto& p : points.points) {
    const double h = out.table.SignedDistance(p.cast<double>());
    if (h > 0.01 && h < 0.3) above.push_back(p);
  }
  EuclideanClusterConfig cluster_config;
  cluster_config.tolerance_m = 0.01;
  cluster_config.min_points = 50;
  const auto clusters = ExtractEuclideanClusters(above, cluster_config);
  if (clusters.empty()) return out;
  std::vector<Eigen::Vector3f> object;
  for (std::uint32_t i : clusters.front()) object.push_back(above[i]);
  out.object = PointCloud::Unorganized(std::move(object));
  out.found = true;
  return out;
}

}  // namespace graspd::testing
