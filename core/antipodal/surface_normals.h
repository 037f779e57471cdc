#pragma once
// Surface normals and local surface frames by PCA, the first step of the
// antipodal sampler (core/antipodal/antipodal_grasp_sampler.h). Points and
// results are in one frame F; radii in the points' units (metres).
// Pure functions over immutable inputs: thread-safe.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/point_kd_tree.h"

namespace graspd {

// How normals are signed: towards a viewpoint (single-view scans), or away
// from a centre (complete models, where a viewpoint inside the object would
// point every normal inwards).
struct NormalOrientation {
  Eigen::Vector3f reference = Eigen::Vector3f::Zero();
  bool away_from_reference = false;
};

// For each of `points` (the points `tree` was built from), the unit normal of
// the points within `radius` (smallest principal axis of their covariance),
// signed by `orientation`. A zero vector where fewer than 3 points are within
// the radius or they are collinear. Precondition: radius > 0.
std::vector<Eigen::Vector3f> EstimateSurfaceNormals(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& points,
                                                    float radius,
                                                    const NormalOrientation& orientation);

// The same normals computed on first use and kept: the sampler needs them only
// near its samples and at the jaws' contacts, often a small part of the
// object. Not thread-safe (it fills its cache); the referenced tree and points
// must outlive it.
class LazySurfaceNormals {
 public:
  LazySurfaceNormals(const PointKdTree& tree, const std::vector<Eigen::Vector3f>& points,
                     float radius, const NormalOrientation& orientation);
  // The normal of points[i] (zero where it has none), as EstimateSurfaceNormals.
  const Eigen::Vector3f& operator[](std::uint32_t i) {
    if (!known_[i]) Compute(i);
    return normals_[i];
  }
  std::size_t computed() const { return computed_; }

 private:
  void Compute(std::uint32_t i);

  const PointKdTree& tree_;
  const std::vector<Eigen::Vector3f>& points_;
  float radius_;
  NormalOrientation orientation_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<bool> known_;
  std::size_t computed_ = 0;
};

// Local surface frame at a point (as in GPD): `normal` is the dominant axis of
// the neighbours' normals (sum of n nᵀ), signed like the point's own normal;
// `curvature_axis` the least varying axis (a cylinder's axis), `binormal` =
// normal × curvature_axis (the direction of strongest curvature), so
// (binormal, curvature_axis, -normal) is right-handed.
struct LocalSurfaceFrame {
  Eigen::Vector3f normal, curvature_axis, binormal;
};

// std::nullopt when `own_normal` is zero or fewer than 3 neighbours within
// `radius` of `point` have a normal. `normals` are indexed like the points the
// tree was built from.
std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius);
std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    LazySurfaceNormals& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius);

}  // namespace graspd
