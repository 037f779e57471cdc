#pragma once
// Surface normals and curvature by PCA of each point's neighbours within a
// radius, over the project's kd-tree: the one normal estimator of core/, used
// by the antipodal sampler (core/antipodal) and by pipeline B's cylinder and
// region-growing segmentation (core/object_segmentation). Points and normals
// are in one frame F; radii in the points' units (metres).
//
// Semantics are PCL's NormalEstimation with a radius search (tests/core/antipodal/
// surface_normals_test.cc holds them to PCL as the oracle):
// - neighbours of p: the points q with |q - p|² < radius_m² (strict; both in
//   float, as FLANN computes them), p itself included;
// - fewer than 3 neighbours: no normal;
// - normal: the eigenvector of the smallest eigenvalue of the neighbours'
//   covariance (about their mean, over n);
// - curvature (surface variation): λ0 / (λ0 + λ1 + λ2), in [0, 1/3];
// - signed by NormalOrientation; towards a viewpoint v keeps n·(v - p) >= 0,
//   as PCL's flipNormalTowardsViewpoint.
// Differences from PCL, by design: "no normal" is a zero normal (PCL: NaN; test
// with HasNormal) and a NaN curvature; collinear or coincident neighbours also
// give no normal (PCL: an arbitrary perpendicular with curvature 0); the
// covariance is accumulated in double about p (PCL: float), so results agree
// to rounding, not bit for bit.
// Pure functions over immutable inputs: thread-safe. LazySurfaceNormals is not.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/point_kd_tree.h"

namespace graspd {

// How normals are signed: towards a viewpoint (single-view scans), or away
// from a centre (complete models, where a viewpoint inside the object would
// point every normal inwards). `reference` is in frame F.
struct NormalOrientation {
  Eigen::Vector3f reference = Eigen::Vector3f::Zero();
  bool away_from_reference = false;
};

// Whether an estimated normal exists (unit) rather than the zero "none".
inline bool HasNormal(const Eigen::Vector3f& normal) { return normal.squaredNorm() > 0.5f; }

// For each of `points` (the points `tree` was built from), its unit normal, or
// zero where it has none (see above). Precondition: radius_m > 0.
std::vector<Eigen::Vector3f> EstimateSurfaceNormals(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& points,
                                                    double radius_m,
                                                    const NormalOrientation& orientation);

struct NormalsAndCurvature {
  std::vector<Eigen::Vector3f> normals;  // as EstimateSurfaceNormals
  std::vector<float> curvature;          // λ0 / (λ0 + λ1 + λ2); NaN where no normal
};

// Normals and curvature in one pass, indexed like `points`.
NormalsAndCurvature EstimateNormalsAndCurvature(const PointKdTree& tree,
                                                const std::vector<Eigen::Vector3f>& points,
                                                double radius_m,
                                                const NormalOrientation& orientation);

// The same normals computed on first use and kept: the sampler needs them only
// near its samples and at the jaws' contacts, often a small part of the
// object. Not thread-safe (it fills its cache); the referenced tree and points
// must outlive it.
class LazySurfaceNormals {
 public:
  LazySurfaceNormals(const PointKdTree& tree, const std::vector<Eigen::Vector3f>& points,
                     double radius_m, const NormalOrientation& orientation);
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
  double radius_m_;
  NormalOrientation orientation_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<bool> known_;
  std::size_t computed_ = 0;
};

}  // namespace graspd
