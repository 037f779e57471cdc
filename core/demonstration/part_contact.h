#pragma once
// Contact between two rigid point models: every point of A within `radius` of
// some point of B, and every point of B within `radius` of some point of A,
// with X_AB the pose of B's frame in A's frame. A dual-tree walk over both
// kd-trees (each built once in its own part frame) prunes node pairs whose
// bounding spheres / boxes are farther apart than the radius, so the cost
// follows the size of the overlap, not of the parts.
// Thread-safe (reads the trees, writes only the caller's vectors).

#include <cstdint>
#include <vector>

#include "core/common/geometry.h"
#include "core/mesh/point_kd_tree.h"

namespace graspd {

// near_a / near_b are resized to a.size() / b.size() if needed; entries of
// points found in contact are set to 1 (others are left as they were), indexed
// by the points' original order.
void FindContacts(const PointKdTree& a, const PointKdTree& b, const Pose& X_AB, float radius,
                  std::vector<std::uint8_t>& near_a, std::vector<std::uint8_t>& near_b);

}  // namespace graspd
