#include "core/object_segmentation/vertical_plane_handle_segmenter.h"

#include <algorithm>
#include <iterator>

#include "core/segmentation/euclidean_clusterer.h"

namespace graspd::internal {
namespace {

// Candidates (indices into `input`) → the largest cluster, as input indices.
std::vector<std::uint32_t> LargestCluster(const MethodInput& input,
                                          const std::vector<std::uint32_t>& candidates,
                                          const SegmentationConfig& config) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(candidates.size());
  for (const std::uint32_t i : candidates) points.push_back(input.points[i]);
  EuclideanClusterConfig cluster_config;
  cluster_config.tolerance_m = config.handle_cluster_tolerance_m;
  cluster_config.min_points = static_cast<std::size_t>(config.min_handle_points);
  const auto clusters = ExtractEuclideanClusters(points, cluster_config);
  std::vector<std::uint32_t> out;
  if (clusters.empty()) return out;
  out.reserve(clusters.front().size());
  for (const std::uint32_t c : clusters.front()) out.push_back(candidates[c]);
  return out;
}

}  // namespace

ObjectSegment SegmentVerticalPlaneWithHandle(const MethodInput& input,
                                             const SegmentationContext& context,
                                             const SegmentationConfig& config) {
  ObjectSegment out;
  const PlaneAxisConstraint constraint =
      context.up_F ? PlaneAxisConstraint::kNormalAcrossAxis : PlaneAxisConstraint::kNone;
  std::optional<PlaneSegment> plane =
      FitObjectPlane(input, constraint, context.up_F.value_or(Eigen::Vector3d::UnitZ()), context,
                     config, &out.reason);
  if (!plane) return out;
  out.plane = plane->plane;

  // The plane's normal points at the sensor, so "between the plane and the
  // sensor" is a positive signed distance. The lower bound is at least the
  // inlier band: inliers are the plane, never the handle.
  const double low = std::max(config.handle_min_distance_m, config.plane_distance_m);
  const std::vector<std::uint32_t> candidates =
      PointsInBand(input.points, plane->plane, low, config.handle_max_distance_m);
  const std::vector<std::uint32_t> handle = LargestCluster(input, candidates, config);
  if (handle.empty()) {
    out.reason = "no handle: " + std::to_string(candidates.size()) +
                 " points in front of the plane, no cluster of " +
                 std::to_string(config.min_handle_points);
  }
  out.handle = SubsetCloud(input, handle);

  std::vector<std::uint32_t> object;
  object.reserve(plane->inliers.size() + handle.size());
  std::set_union(plane->inliers.begin(), plane->inliers.end(), handle.begin(), handle.end(),
                 std::back_inserter(object));
  out.points = SubsetCloud(input, object);
  return out;
}

}  // namespace graspd::internal
