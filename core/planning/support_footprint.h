#pragma once
// The visible extent of the support plane: the 2-D convex hull of its inliers
// in plane coordinates. An object stands on the support when its centroid
// projects inside; clusters beside the table (a chair, the floor beyond an
// edge) do not. Immutable after construction; thread-safe.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"

namespace graspd {

class SupportFootprint {
 public:
  SupportFootprint(const std::vector<Eigen::Vector3f>& points,
                   const std::vector<std::uint32_t>& inliers, const Plane& plane);

  bool Supports(const Eigen::Vector3d& p_F) const;

 private:
  Eigen::Vector2d ToPlane(const Eigen::Vector3d& p) const { return {p.dot(e1_), p.dot(e2_)}; }
  Eigen::Vector3d e1_, e2_;
  std::vector<Eigen::Vector2d> hull_;
};

}  // namespace graspd
