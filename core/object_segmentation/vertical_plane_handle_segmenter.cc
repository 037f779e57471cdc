#include "core/object_segmentation/vertical_plane_handle_segmenter.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <unordered_set>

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

// The candidates whose projection onto the plane falls in or next to a cell
// (of `cell_m`, in plane coordinates) holding an inlier: a handle is mounted
// on the door, while the floor or a shelf in front of it project outside.
std::vector<std::uint32_t> OverThePlane(const MethodInput& input, const PlaneSegment& plane,
                                        const std::vector<std::uint32_t>& candidates,
                                        double cell_m) {
  const Eigen::Vector3d u = plane.plane.normal.unitOrthogonal();
  const Eigen::Vector3d v = plane.plane.normal.cross(u);
  const auto cell_of = [&](const Eigen::Vector3f& p, int du, int dv) {
    const Eigen::Vector3d q = p.cast<double>();
    const auto a = static_cast<std::int64_t>(std::floor(u.dot(q) / cell_m)) + du;
    const auto b = static_cast<std::int64_t>(std::floor(v.dot(q) / cell_m)) + dv;
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffu);
  };
  std::unordered_set<std::uint64_t> occupied;
  for (const std::uint32_t i : plane.inliers) occupied.insert(cell_of(input.points[i], 0, 0));
  std::vector<std::uint32_t> out;
  for (const std::uint32_t i : candidates) {
    bool over = false;
    for (int du = -1; du <= 1 && !over; ++du) {
      for (int dv = -1; dv <= 1 && !over; ++dv) {
        over = occupied.count(cell_of(input.points[i], du, dv)) > 0;
      }
    }
    if (over) out.push_back(i);
  }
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
  const std::vector<std::uint32_t> candidates = OverThePlane(
      input, *plane, PointsInBand(input.points, plane->plane, low, config.handle_max_distance_m),
      config.handle_cluster_tolerance_m);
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
