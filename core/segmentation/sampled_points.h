#pragma once
// A working set of points taken from a source PointCloud, each remembering
// which source point it came from (for organized clouds: the pixel index
// v * width + u), so later stages can report image boxes.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace graspd {

struct SampledPoints {
  std::vector<Eigen::Vector3f> points;      // p_FP, metres, all finite
  std::vector<std::uint32_t> source_index;  // same size as points

  std::size_t size() const { return points.size(); }
  void reserve(std::size_t n) {
    points.reserve(n);
    source_index.reserve(n);
  }
  void push_back(const Eigen::Vector3f& p, std::uint32_t source) {
    points.push_back(p);
    source_index.push_back(source);
  }
};

}  // namespace graspd
