#pragma once
// Local surface frames for the antipodal sampler (as in GPD), from the PCA
// normals of core/mesh/surface_normals.h. Points, normals and frames are in one
// frame F; radii in the points' units (metres). Pure functions: thread-safe
// over immutable normals (not over a shared LazySurfaceNormals, which fills
// its cache).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/point_kd_tree.h"
#include "core/mesh/surface_normals.h"

namespace graspd {

// `normal` is the dominant axis of the neighbours' normals (sum of n nᵀ),
// signed like the point's own normal; `curvature_axis` the least varying axis
// (a cylinder's axis), `binormal` = normal × curvature_axis (the direction of
// strongest curvature), so (binormal, curvature_axis, -normal) is right-handed.
struct LocalSurfaceFrame {
  Eigen::Vector3f normal, curvature_axis, binormal;
};

// std::nullopt when `own_normal` is zero or fewer than 3 neighbours within
// `radius_m` of `point` (inclusive) have a normal. `normals` are indexed like
// the points the tree was built from.
std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius_m);
std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    LazySurfaceNormals& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius_m);

}  // namespace graspd
