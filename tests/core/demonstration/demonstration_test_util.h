#pragma once
// Hand-built point models for the demonstration tests.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/geometry.h"

namespace graspd::testing {

// Grid on the plane z = 0 of the part frame, [-half, half]^2, `step` apart.
inline std::vector<Eigen::Vector3f> PlaneGrid(float half_m, float step_m) {
  std::vector<Eigen::Vector3f> points;
  const int n = static_cast<int>(std::lround(2.0f * half_m / step_m));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) points.emplace_back(-half_m + i * step_m, -half_m + j * step_m, 0);
  }
  return points;
}

// Surface grid of the cube [0, side]^3: every lattice point with a coordinate
// on a face, `cells` intervals per edge, no duplicates.
inline std::vector<Eigen::Vector3f> CubeSurfaceGrid(float side_m, int cells) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= cells; ++i) {
    for (int j = 0; j <= cells; ++j) {
      for (int k = 0; k <= cells; ++k) {
        const bool on_face = i == 0 || j == 0 || k == 0 || i == cells || j == cells || k == cells;
        if (on_face) points.emplace_back(Eigen::Vector3f(i, j, k) * (side_m / cells));
      }
    }
  }
  return points;
}

// A pose with a rotation about a skew axis, so frame mistakes show.
inline Pose SkewPose(double angle_rad, const Eigen::Vector3d& p_m) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  X.translation() = p_m;
  return X;
}

}  // namespace graspd::testing
