#include "core/object_segmentation/region_growing_segmenter.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <limits>
#include <numbers>

#include "core/mesh/point_kd_tree.h"
#include "core/mesh/surface_normals.h"
#include "core/object_segmentation/seeded_ransac.h"

namespace graspd::internal {

ObjectSegment SegmentRegionGrowing(const MethodInput& input, const SegmentationContext& context,
                                   const SegmentationConfig& config) {
  ObjectSegment out;
  const auto min_points = static_cast<std::size_t>(config.min_region_points);
  if (input.points.size() < min_points) {
    out.reason = "no region: " + std::to_string(input.points.size()) + " points, fewer than " +
                 std::to_string(min_points);
    return out;
  }
  const PointKdTree tree(input.points);
  const NormalsAndCurvature estimated = EstimateNormalsAndCurvature(
      tree, input.points, config.normal_radius_m,
      {context.sensor_origin_F.cast<float>(), /*away_from_reference=*/false});
  // Points without a normal get PCL's NaN and stay out of the indices (the
  // growing searches and reads only indexed points).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  normals->resize(input.points.size());
  auto with_normal = pcl::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < input.points.size(); ++i) {
    const Eigen::Vector3f& n = estimated.normals[i];
    if (!HasNormal(n)) {
      (*normals)[i] = pcl::Normal(nan, nan, nan, nan);
      continue;
    }
    (*normals)[i] = pcl::Normal(n.x(), n.y(), n.z(), estimated.curvature[i]);
    with_normal->push_back(static_cast<pcl::index_t>(i));
  }

  // PCL 1.13's RegionGrowing reads its first seed without checking that any
  // point is left: with no point that has a normal it dereferences an empty
  // vector (found by fuzz/object_model_fuzzer: a sparse view, no neighbours
  // within normal_radius_m).
  if (with_normal->size() < std::max<std::size_t>(min_points, 1)) {
    out.reason = "no region: " + std::to_string(with_normal->size()) +
                 " points with a surface normal, fewer than " + std::to_string(min_points);
    return out;
  }
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setInputCloud(ToPclCloud(input.points));
  growing.setIndices(with_normal);
  growing.setInputNormals(normals);
  growing.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  growing.setNumberOfNeighbours(static_cast<unsigned>(config.region_neighbours));
  growing.setMinClusterSize(config.min_region_points);
  growing.setMaxClusterSize(std::numeric_limits<int>::max());
  growing.setSmoothnessThreshold(
      static_cast<float>(config.region_smoothness_deg * std::numbers::pi / 180.0));
  growing.setCurvatureThreshold(static_cast<float>(config.region_curvature));
  std::vector<pcl::PointIndices> regions;
  growing.extract(regions);

  const auto largest = std::max_element(
      regions.begin(), regions.end(),
      [](const auto& a, const auto& b) { return a.indices.size() < b.indices.size(); });
  if (largest == regions.end()) {
    out.reason = "no smooth region of at least " + std::to_string(min_points) + " points";
    return out;
  }
  std::vector<std::uint32_t> kept(largest->indices.begin(), largest->indices.end());
  std::sort(kept.begin(), kept.end());
  out.points = SubsetCloud(input, kept);
  return out;
}

}  // namespace graspd::internal
