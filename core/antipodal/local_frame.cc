#include "core/antipodal/local_frame.h"

#include <Eigen/Eigenvalues>

namespace graspd {

namespace {

template <typename Normals>
std::optional<LocalSurfaceFrame> FrameFrom(const PointKdTree& tree, Normals& normals,
                                           const Eigen::Vector3f& point,
                                           const Eigen::Vector3f& own_normal, float radius_m) {
  if (!HasNormal(own_normal)) return std::nullopt;
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  tree.ForEachInRadius(point, radius_m, [&](std::uint32_t j, float) {
    const Eigen::Vector3f& nj = normals[j];
    if (!HasNormal(nj)) return;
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

std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    const std::vector<Eigen::Vector3f>& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius_m) {
  return FrameFrom(tree, normals, point, own_normal, radius_m);
}

std::optional<LocalSurfaceFrame> EstimateLocalFrame(const PointKdTree& tree,
                                                    LazySurfaceNormals& normals,
                                                    const Eigen::Vector3f& point,
                                                    const Eigen::Vector3f& own_normal,
                                                    float radius_m) {
  return FrameFrom(tree, normals, point, own_normal, radius_m);
}

}  // namespace graspd
