#include "core/segmentation/oriented_box_fitter.h"

#include <algorithm>
#include <limits>

#include <Eigen/Eigenvalues>

#include "core/common/check.h"

namespace graspd {
namespace {

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3f>& points,
                     const std::vector<std::uint32_t>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : indices) mean += points[i].cast<double>();
  return mean / static_cast<double>(indices.size());
}

// Tight box in the frame whose axes are R's columns, around the points.
BoxFit BoxInAxes(const std::vector<Eigen::Vector3f>& points,
                 const std::vector<std::uint32_t>& indices, const Eigen::Matrix3d& R,
                 const Eigen::Vector3d& centroid, double margin_m, double min_z_extent) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (auto i : indices) {
    const Eigen::Vector3d q = R.transpose() * (points[i].cast<double>() - centroid);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.z() = std::min(lo.z(), min_z_extent);
  lo.array() -= margin_m;
  hi.array() += margin_m;
  BoxFit fit;
  fit.centroid = centroid;
  fit.box.X_FB.linear() = R;
  fit.box.X_FB.translation() = centroid + R * (0.5 * (lo + hi));
  fit.box.size_m = hi - lo;
  return fit;
}

}  // namespace

BoxFit FitPcaBox(const std::vector<Eigen::Vector3f>& points,
                 const std::vector<std::uint32_t>& indices, double margin_m) {
  GRASPD_CHECK(!indices.empty());
  const Eigen::Vector3d centroid = Mean(points, indices);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (auto i : indices) {
    const Eigen::Vector3d q = points[i].cast<double>() - centroid;
    cov.noalias() += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Matrix3d R;
  // Eigen sorts ascending; the box's x is the major axis.
  R.col(0) = eig.eigenvectors().col(2);
  R.col(1) = eig.eigenvectors().col(1);
  R.col(2) = R.col(0).cross(R.col(1)).normalized();
  return BoxInAxes(points, indices, R, centroid, margin_m, std::numeric_limits<double>::max());
}

BoxFit FitSupportAlignedBox(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<std::uint32_t>& indices, const Plane& support,
                            double margin_m, bool extend_to_support) {
  GRASPD_CHECK(!indices.empty());
  const Eigen::Vector3d centroid = Mean(points, indices);
  const Eigen::Vector3d z = support.normal.normalized();
  // Any in-plane basis (e1, e2), then 2-D PCA of the footprint within it.
  Eigen::Vector3d e1 = z.unitOrthogonal();
  Eigen::Vector3d e2 = z.cross(e1);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (auto i : indices) {
    const Eigen::Vector3d q = points[i].cast<double>() - centroid;
    const Eigen::Vector2d f(q.dot(e1), q.dot(e2));
    cov.noalias() += f * f.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  Eigen::Matrix3d R;
  R.col(0) = (major.x() * e1 + major.y() * e2).normalized();
  R.col(2) = z;
  R.col(1) = z.cross(R.col(0));
  // The plane, in box coordinates relative to the centroid, sits at z = -distance.
  const double min_z =
      extend_to_support ? -support.SignedDistance(centroid) : std::numeric_limits<double>::max();
  return BoxInAxes(points, indices, R, centroid, margin_m, min_z);
}

}  // namespace graspd
