#include "core/antipodal/surface_normals.h"

#include <Eigen/Eigenvalues>

namespace graspd {

namespace {

Eigen::Vector3f NormalAt(const PointKdTree& tree, const std::vector<Eigen::Vector3f>& points,
                         std::size_t i, float radius, const NormalOrientation& orientation) {
  const Eigen::Vector3f& q = points[i];
  // Moments about the query point itself: one pass, and no cancellation
  // from large absolute coordinates.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  int n = 0;
  tree.ForEachInRadius(q, radius, [&](std::uint32_t j, float) {
    const Eigen::Vector3d d = (points[j] - q).cast<double>();
    sum += d;
    second.noalias() += d * d.transpose();
    ++n;
  });
  if (n < 3) return Eigen::Vector3f::Zero();
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = second / n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov);
  const Eigen::Vector3d& values = solver.eigenvalues();
  // Collinear (or coincident) neighbours span no plane.
  if (!(values(1) > 1e-12 * std::max(1.0, values(2)))) return Eigen::Vector3f::Zero();
  Eigen::Vector3f normal = solver.eigenvectors().col(0).cast<float>().normalized();
  if (!normal.allFinite()) return Eigen::Vector3f::Zero();
  const float side = normal.dot(orientation.reference - q);
  if ((side < 0.0f) != orientation.away_from_reference) normal = -normal;
  return normal;
}

template <typename Normals>
std::optional<LocalSurfaceFrame> FrameFrom(const PointKdTree& tree, Normals& normals,
                                           const Eigen::Vector3f& point,
                                           const Eigen::Vector3f& own_normal, float radius) {
  if (own_normal.squaredNorm() < 0.5f) return std::nullopt;
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  tree.ForEachInRadius(point, radius, [&](std::uint32_t j, float) {
    const Eigen::Vector3f& nj = normals[j];
    if (nj.squaredNorm() < 0.5f) return;
    const Eigen::Vector3d d = nj.cast<double>();
    outer.noalias() += d * d.transpose();
    ++n;
  });
  if (n < 3) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(outer);
  LocalSurfaceFrame frame;
  frame.normal = solver.eigenvectors().col(2).cast<float>().normalized();
  if (frame.normal.dot(own_normal) < 0.0f) frame.normal = -frame.normal;
  // Re-orthogonalise: computeDirect's vectors are orthogonal only to float
  // precision on near-degenerate (flat) patches.
  Eigen::Vector3f axis = solver.eigenvectors().col(0).cast<float>();
  axis -= axis.dot(frame.normal) * frame.normal;
  if (axis.squaredNorm() < 1e-12f) axis = frame.normal.unitOrthogonal();
  frame.curvature_axis = axis.normalized();
  frame.binormal = frame.normal.cross(frame.curvature_axis);
  if (!frame.normal.allFinite() || !frame.binormal.allFinite()) return std::nullopt;
  return frame;
}

}  // namespace

std::vector<Eigen::Vector3f> EstimateSurfaceNormals(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& points,
                                                    float radius,
                                                    const NormalOrientation& orientation) {
  std::vector<Eigen::Vector3f> normals(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    normals[i] = NormalAt(tree, points, i, radius, orientation);
  }
  return normals;
}

LazySurfaceNormals::LazySurfaceNormals(const PointKdTree& tree,
                                       const std::vector<Eigen::Vector3f>& points, float radius,
                                       const NormalOrientation& orientation)
    : tree_(tree),
      points_(points),
      radius_(radius),
      orientation_(orientation),
      normals_(points.size(), Eigen::Vector3f::Zero()),
      known_(points.size(), false) {}

void LazySurfaceNormals::Compute(std::uint32_t i) {
  normals_[i] = NormalAt(tree_, points_, i, radius_, orientation_);
  known_[i] = true;
  ++computed_;
}

std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius) {
  return FrameFrom(tree, normals, point, own_normal, radius);
}

std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    LazySurfaceNormals& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius) {
  return FrameFrom(tree, normals, point, own_normal, radius);
}

}  // namespace graspd
