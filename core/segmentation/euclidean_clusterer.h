#pragma once
// Euclidean cluster extraction (as pcl::EuclideanClusterExtraction): points
// are connected when closer than the tolerance; clusters are the connected
// components with a size in [min_points, max_points], largest first. Uses a
// hashed grid of tolerance-sized cells and union-find, so each point only
// meets the points of its 27 neighbouring cells; O(N) expected. Thread-safe.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace graspd {

struct EuclideanClusterConfig {
  double tolerance_m = 0.02;
  std::size_t min_points = 1;
  std::size_t max_points = 1u << 30;
};

// Each cluster lists indices into `points`, ascending; clusters sorted by size,
// largest first. Precondition: finite points, tolerance_m > 0.
std::vector<std::vector<std::uint32_t>> ExtractEuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const EuclideanClusterConfig& config);

}  // namespace graspd
