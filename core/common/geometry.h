#pragma once
// Plain geometric value types shared by core units. Frames follow Drake's
// notation: X_AB is the pose of frame B in frame A, p_AP a point P in A.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspd {

// Rigid transform; metres. X_AB maps p_BP to p_AP.
using Pose = Eigen::Isometry3d;

// Axis-aligned box in some frame; min <= max componentwise when valid.
struct AxisAlignedBox {
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(1e9);
  bool Contains(const Eigen::Vector3f& p) const {
    return p.x() >= min_m.x() && p.y() >= min_m.y() && p.z() >= min_m.z() && p.x() <= max_m.x() &&
           p.y() <= max_m.y() && p.z() <= max_m.z();
  }
};

// Oriented box: X_FB is the pose of the box frame B (origin at the box centre,
// axes along its edges) in the cloud frame F; size_m the full edge lengths
// along B's x, y, z.
struct OrientedBox {
  Pose X_FB = Pose::Identity();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

// Plane n·p + d = 0 in frame F, n a unit normal pointing towards the sensor
// (or against gravity when a gravity axis was given).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  double SignedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

// Axis-aligned pixel rectangle [x, x + width) x [y, y + height).
struct ImageBox {
  int x = 0, y = 0, width = 0, height = 0;
  bool Contains(int u, int v) const { return u >= x && v >= y && u < x + width && v < y + height; }
};

}  // namespace graspd
