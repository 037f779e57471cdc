// Dual-tree walk. B's points and node centres are moved into A's frame once
// per call (linear, cheap); a node pair is skipped when the distance from A's
// box to B's centre exceeds B's bounding radius plus the contact radius.
#include "core/demonstration/part_contact.h"

#include <utility>

namespace graspd {
namespace {

struct NodeSphere {
  Eigen::Vector3f centre_A;  // B's node centre, in A's frame
  float radius = 0.0f;
};

}  // namespace

void FindContacts(const PointKdTree& a, const PointKdTree& b, const Pose& X_AB, float radius,
                  std::vector<std::uint8_t>& near_a, std::vector<std::uint8_t>& near_b) {
  if (near_a.size() < a.size()) near_a.resize(a.size(), 0);
  if (near_b.size() < b.size()) near_b.resize(b.size(), 0);
  if (a.size() == 0 || b.size() == 0 || !(radius >= 0.0f)) return;
  const Eigen::Matrix3f R_AB = X_AB.linear().cast<float>();
  const Eigen::Vector3f p_AB = X_AB.translation().cast<float>();

  std::vector<Eigen::Vector3f> points_b_A(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) points_b_A[i] = R_AB * b.ordered_points()[i] + p_AB;
  std::vector<NodeSphere> spheres(b.nodes().size());
  for (std::size_t n = 0; n < spheres.size(); ++n) {
    const PointKdTree::Node& node = b.nodes()[n];
    spheres[n].centre_A = R_AB * (0.5f * (node.box_min + node.box_max)) + p_AB;
    spheres[n].radius = 0.5f * (node.box_max - node.box_min).norm();
  }

  const float r2 = radius * radius;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const PointKdTree::Node& na = a.nodes()[ia];
    const PointKdTree::Node& nb = b.nodes()[ib];
    const NodeSphere& sb = spheres[ib];
    const float reach = sb.radius + radius;
    if (PointKdTree::BoxDistanceSquared(na, sb.centre_A) > reach * reach) continue;
    if (na.is_leaf() && nb.is_leaf()) {
      for (std::uint32_t i = na.begin; i < na.end; ++i) {
        const Eigen::Vector3f& p = a.ordered_points()[i];
        for (std::uint32_t j = nb.begin; j < nb.end; ++j) {
          if ((points_b_A[j] - p).squaredNorm() <= r2) {
            near_a[a.ordered_indices()[i]] = 1;
            near_b[b.ordered_indices()[j]] = 1;
          }
        }
      }
      continue;
    }
    // Split the larger node (by point count) so both sides shrink together.
    const bool split_a = nb.is_leaf() || (!na.is_leaf() && na.end - na.begin >= nb.end - nb.begin);
    if (split_a) {
      stack.emplace_back(na.left, ib);
      stack.emplace_back(na.right, ib);
    } else {
      stack.emplace_back(ia, nb.left);
      stack.emplace_back(ia, nb.right);
    }
  }
}

}  // namespace graspd
