#pragma once
// Static kd-tree over 3-D points for radius searches, built once (a rigid
// part's model cloud in its own frame). Median split on the widest axis of
// each node's tight bounding box; leaves hold up to leaf_size points stored
// contiguously in tree order for cache-friendly scans. Pruning uses the tight
// boxes, so far queries stop near the root. Distances are Euclidean, in the
// points' units; a point at exactly `radius` is inside.
// Thread-safe for concurrent searches after construction (immutable).

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace graspd {

class PointKdTree {
 public:
  static constexpr std::uint32_t kNoChild = 0xffffffffu;
  struct Node {
    Eigen::Vector3f box_min, box_max;  // tight bounds of the node's points
    std::uint32_t begin = 0, end = 0;  // range in ordered_points()
    std::uint32_t left = kNoChild, right = kNoChild;
    bool is_leaf() const { return left == kNoChild; }
  };

  // Points must be finite (the caller validates); an empty set gives an empty
  // tree whose searches find nothing. leaf_size >= 1.
  explicit PointKdTree(const std::vector<Eigen::Vector3f>& points, std::uint32_t leaf_size = 16);

  // Calls visit(original_index, squared_distance) for each point within radius.
  template <typename Visit>
  void ForEachInRadius(const Eigen::Vector3f& q, float radius, Visit&& visit) const;
  // Original indices of the points within radius, ascending.
  std::vector<std::uint32_t> RadiusSearch(const Eigen::Vector3f& q, float radius) const;
  bool AnyWithin(const Eigen::Vector3f& q, float radius) const;

  std::size_t size() const { return ordered_points_.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }  // nodes()[0] is the root
  const std::vector<Eigen::Vector3f>& ordered_points() const { return ordered_points_; }
  const std::vector<std::uint32_t>& ordered_indices() const { return ordered_indices_; }

  static float BoxDistanceSquared(const Node& node, const Eigen::Vector3f& q) {
    const Eigen::Vector3f below = (node.box_min - q).cwiseMax(0.0f);
    const Eigen::Vector3f above = (q - node.box_max).cwiseMax(0.0f);
    return below.squaredNorm() + above.squaredNorm();
  }

 private:
  // The one traversal behind every query: visit(original_index, squared_distance)
  // returns false to stop the search early; returns false when it was stopped.
  template <typename Visit>
  bool VisitInRadius(const Eigen::Vector3f& q, float radius, Visit&& visit) const;
  std::uint32_t Build(std::uint32_t begin, std::uint32_t end, std::uint32_t leaf_size);

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3f> ordered_points_;
  std::vector<std::uint32_t> ordered_indices_;
};

template <typename Visit>
bool PointKdTree::VisitInRadius(const Eigen::Vector3f& q, float radius, Visit&& visit) const {
  if (nodes_.empty() || !(radius >= 0.0f)) return true;
  const float r2 = radius * radius;
  // Median splits keep the depth <= log2(n) + 1 < 64.
  std::array<std::uint32_t, 64> stack;
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (BoxDistanceSquared(node, q) > r2) continue;
    if (node.is_leaf()) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        const float d2 = (ordered_points_[i] - q).squaredNorm();
        if (d2 <= r2 && !visit(ordered_indices_[i], d2)) return false;
      }
      continue;
    }
    stack[top++] = node.left;
    stack[top++] = node.right;
  }
  return true;
}

template <typename Visit>
void PointKdTree::ForEachInRadius(const Eigen::Vector3f& q, float radius, Visit&& visit) const {
  VisitInRadius(q, radius, [&](std::uint32_t i, float d2) {
    visit(i, d2);
    return true;
  });
}

}  // namespace graspd
