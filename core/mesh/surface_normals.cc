#include "core/mesh/surface_normals.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace graspd {

namespace {

// PCL's radius test: squared distance < radius², the bound rounded to float
// from double as KdTreeFLANN::radiusSearch passes it. The tree's inclusive
// query radius is a hair larger, so it visits a superset to filter.
struct NeighbourBound {
  float query_radius;
  float squared;
};

NeighbourBound BoundFor(double radius_m) {
  return {static_cast<float>(radius_m) * (1.0f + 1e-6f), static_cast<float>(radius_m * radius_m)};
}

struct PcaPatch {
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float curvature = std::numeric_limits<float>::quiet_NaN();
};

PcaPatch PcaPatchAt(const PointKdTree& tree, const std::vector<Eigen::Vector3f>& points,
                    std::size_t i, const NeighbourBound& bound,
                    const NormalOrientation& orientation) {
  PcaPatch patch;
  const Eigen::Vector3f& q = points[i];
  // Moments about the query point itself: one pass, and no cancellation
  // from large absolute coordinates.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  int n = 0;
  tree.ForEachInRadius(q, bound.query_radius, [&](std::uint32_t j, float d2) {
    if (!(d2 < bound.squared)) return;
    const Eigen::Vector3d d = (points[j] - q).cast<double>();
    sum += d;
    second.noalias() += d * d.transpose();
    ++n;
  });
  if (n < 3) return patch;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = second / n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov);
  const Eigen::Vector3d& values = solver.eigenvalues();
  // Collinear (or coincident) neighbours span no plane.
  if (!(values(1) > 1e-12 * std::max(1.0, values(2)))) return patch;
  Eigen::Vector3f normal = solver.eigenvectors().col(0).cast<float>().normalized();
  if (!normal.allFinite()) return patch;
  const float side = normal.dot(orientation.reference - q);
  if ((side < 0.0f) != orientation.away_from_reference) normal = -normal;
  patch.normal = normal;
  // PCL's solvePlaneParameters: |λ0| / trace (the trace is > 0 here).
  patch.curvature = static_cast<float>(std::abs(values(0)) / cov.trace());
  return patch;
}

}  // namespace

std::vector<Eigen::Vector3f> EstimateSurfaceNormals(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& points,
                                                    double radius_m,
                                                    const NormalOrientation& orientation) {
  const NeighbourBound bound = BoundFor(radius_m);
  std::vector<Eigen::Vector3f> normals(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    normals[i] = PcaPatchAt(tree, points, i, bound, orientation).normal;
  }
  return normals;
}

NormalsAndCurvature EstimateNormalsAndCurvature(const PointKdTree& tree,
                                                const std::vector<Eigen::Vector3f>& points,
                                                double radius_m,
                                                const NormalOrientation& orientation) {
  const NeighbourBound bound = BoundFor(radius_m);
  NormalsAndCurvature out;
  out.normals.resize(points.size());
  out.curvature.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PcaPatch patch = PcaPatchAt(tree, points, i, bound, orientation);
    out.normals[i] = patch.normal;
    out.curvature[i] = patch.curvature;
  }
  return out;
}

LazySurfaceNormals::LazySurfaceNormals(const PointKdTree& tree,
                                       const std::vector<Eigen::Vector3f>& points, double radius_m,
                                       const NormalOrientation& orientation)
    : tree_(tree),
      points_(points),
      radius_m_(radius_m),
      orientation_(orientation),
      normals_(points.size(), Eigen::Vector3f::Zero()),
      known_(points.size(), false) {}

void LazySurfaceNormals::Compute(std::uint32_t i) {
  normals_[i] = PcaPatchAt(tree_, points_, i, BoundFor(radius_m_), orientation_).normal;
  known_[i] = true;
  ++computed_;
}

}  // namespace graspd
