#pragma once
// PCA boxes around a set of points. FitPcaBox: axes along the principal
// directions (largest first). FitSupportAlignedBox: z along the support
// plane's normal and x, y along the principal directions of the points'
// footprint on the plane — the box a tabletop object is grasped and
// collision-checked with, stable under the partial views that make a full 3-D
// PCA tilt. Both are tight around the points plus `margin_m` on every side.
// Thread-safe.

#include <cstdint>
#include <vector>

#include "core/common/geometry.h"

namespace graspd {

struct BoxFit {
  OrientedBox box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the points
};

// Precondition: indices non-empty, points finite.
BoxFit FitPcaBox(const std::vector<Eigen::Vector3f>& points,
                 const std::vector<std::uint32_t>& indices, double margin_m = 0.0);

// The box's z axis is support.normal; when extend_to_support is set, the box
// reaches down to the plane (the occluded underside of an object standing on it).
BoxFit FitSupportAlignedBox(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<std::uint32_t>& indices, const Plane& support,
                            double margin_m = 0.0, bool extend_to_support = false);

}  // namespace graspd
