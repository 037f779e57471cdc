#pragma once
// Whether a 4x4 matrix is a rigid transform (finite, rotation orthonormal with
// determinant +1, last row 0 0 0 1): the check behind capture poses, in the
// readers and in ReconstructSparse. Header-only, thread-safe.

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

namespace graspd {

// Empty when rigid within `tolerance`; otherwise why not.
inline std::string WhyNotRigid(const Eigen::Matrix4d& m, double tolerance = 1e-3) {
  if (!m.allFinite()) return "has a non-finite value";
  const Eigen::RowVector4d last = m.row(3);
  if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance) {
    return "last row is not 0 0 0 1";
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > tolerance) {
    return "rotation is not orthonormal (scaled or sheared)";
  }
  if (std::abs(R.determinant() - 1.0) > tolerance) return "rotation has determinant -1 (a mirror)";
  return {};
}

}  // namespace graspd
