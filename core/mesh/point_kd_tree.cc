#include "core/mesh/point_kd_tree.h"

#include <algorithm>
#include <numeric>

namespace graspd {

PointKdTree::PointKdTree(const std::vector<Eigen::Vector3f>& points, std::uint32_t leaf_size) {
  ordered_points_ = points;
  ordered_indices_.resize(points.size());
  std::iota(ordered_indices_.begin(), ordered_indices_.end(), 0u);
  if (points.empty()) return;
  nodes_.reserve(2 * (points.size() / std::max(leaf_size, 1u)) + 1);
  Build(0, static_cast<std::uint32_t>(points.size()), std::max(leaf_size, 1u));
  std::vector<Eigen::Vector3f> ordered(points.size());
  for (std::size_t i = 0; i < ordered.size(); ++i) ordered[i] = points[ordered_indices_[i]];
  ordered_points_ = std::move(ordered);
}

std::uint32_t PointKdTree::Build(std::uint32_t begin, std::uint32_t end, std::uint32_t leaf_size) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.begin = begin;
  node.end = end;
  node.box_min = node.box_max = ordered_points_[ordered_indices_[begin]];
  for (std::uint32_t i = begin; i < end; ++i) {
    const Eigen::Vector3f& p = ordered_points_[ordered_indices_[i]];
    node.box_min = node.box_min.cwiseMin(p);
    node.box_max = node.box_max.cwiseMax(p);
  }
  if (end - begin > leaf_size) {
    int axis = 0;
    (node.box_max - node.box_min).maxCoeff(&axis);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(ordered_indices_.begin() + begin, ordered_indices_.begin() + mid,
                     ordered_indices_.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
                       return ordered_points_[a][axis] < ordered_points_[b][axis];
                     });
    node.left = Build(begin, mid, leaf_size);
    node.right = Build(mid, end, leaf_size);
  }
  nodes_[id] = node;
  return id;
}

std::vector<std::uint32_t> PointKdTree::RadiusSearch(const Eigen::Vector3f& q, float radius) const {
  std::vector<std::uint32_t> found;
  ForEachInRadius(q, radius, [&](std::uint32_t i, float) { found.push_back(i); });
  std::sort(found.begin(), found.end());
  return found;
}

bool PointKdTree::AnyWithin(const Eigen::Vector3f& q, float radius) const {
  return !VisitInRadius(q, radius, [](std::uint32_t, float) { return false; });
}

}  // namespace graspd
