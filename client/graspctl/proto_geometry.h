#pragma once
// graspd.v1 geometry messages as Eigen/core values, for drawing. A missing or
// zero quaternion reads as the identity rotation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/geometry.h"
#include "graspd/v1/geometry.pb.h"
#include "graspd/v1/grasp.pb.h"

namespace graspd::graspctl {

inline Eigen::Vector3d FromProto(const graspd::v1::Vector3& v) { return {v.x(), v.y(), v.z()}; }

inline Pose FromProto(const graspd::v1::Pose& p) {
  Pose X = Pose::Identity();
  const auto& q = p.orientation();
  Eigen::Quaterniond quat(q.w(), q.x(), q.y(), q.z());
  if (quat.norm() > 1e-9) X.linear() = quat.normalized().toRotationMatrix();
  X.translation() = FromProto(p.position());
  return X;
}

inline OrientedBox FromProto(const graspd::v1::OrientedBox& b) {
  return OrientedBox{FromProto(b.pose()), FromProto(b.size_m())};
}

// The 8 corners of a box in its parent frame; corner i has bit k set when it
// lies on the + side of axis k.
inline std::array<Eigen::Vector3d, 8> BoxCorners(const OrientedBox& box) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners[i] = box.X_FB * Eigen::Vector3d(sign.cwiseProduct(box.size_m));
  }
  return corners;
}

// The 12 edges as corner index pairs (corners differing in one bit).
inline constexpr int kBoxEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// A grasp's jaw rectangle in its parent frame: the fingertip centres at
// ±opening/2 along the grasp's x, each jaw `jaw_length_m` long along y.
// Order: (-x,-y), (-x,+y), (+x,+y), (+x,-y).
inline std::array<Eigen::Vector3d, 4> JawRectangle(const graspd::v1::Grasp& g,
                                                   double jaw_length_m) {
  const Pose X_FG = FromProto(g.pose());
  const double hx = 0.5 * g.opening_m(), hy = 0.5 * jaw_length_m;
  return {X_FG * Eigen::Vector3d(-hx, -hy, 0), X_FG * Eigen::Vector3d(-hx, hy, 0),
          X_FG * Eigen::Vector3d(hx, hy, 0), X_FG * Eigen::Vector3d(hx, -hy, 0)};
}

}  // namespace graspd::graspctl
