#pragma once
// Synthetic capture clouds for pipeline D's tests: a table (a 3 mm grid), a
// box standing on it (its faces sampled every 2.5 mm, the bottom left out),
// clutter and uniform outliers; cameras circling the box.

#include <random>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"

namespace graspd::testing {

struct SyntheticCapture {
  PointCloud cloud_W;
  std::vector<Pose> cameras_W;
  OrientedBox box_W;  // the object's true box
};

inline void AddBoxSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double step,
                          std::vector<Eigen::Vector3f>* out) {
  for (double x = lo.x(); x <= hi.x() + 1e-9; x += step) {
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += step) {
      for (double z = lo.z(); z <= hi.z() + 1e-9; z += step) {
        const bool on_side = x < lo.x() + 1e-9 || x > hi.x() - step + 1e-9 || y < lo.y() + 1e-9 ||
                             y > hi.y() - step + 1e-9;
        const bool on_top = z > hi.z() - step + 1e-9;
        if (on_side || on_top) out->emplace_back(x, y, z);
      }
    }
  }
}

inline std::vector<Pose> CirclingCameras(const Eigen::Vector3d& target, double radius,
                                         double height, int count) {
  std::vector<Pose> cameras;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    const Eigen::Vector3d eye =
        target + Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), height);
    const Eigen::Vector3d z = (target - eye).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Pose X = Pose::Identity();
    X.linear().col(0) = x;
    X.linear().col(1) = z.cross(x);
    X.linear().col(2) = z;
    X.translation() = eye;
    cameras.push_back(X);
  }
  return cameras;
}

// with_object = false: the table (and outliers) only, a blank wall.
inline SyntheticCapture MakeSyntheticCapture(bool with_object, unsigned seed = 5) {
  SyntheticCapture s;
  std::vector<Eigen::Vector3f> pts;
  for (double x = -0.25; x <= 0.25; x += 0.003) {
    for (double y = -0.25; y <= 0.25; y += 0.003) pts.emplace_back(x, y, 0.0);
  }
  const Eigen::Vector3d lo(-0.03, -0.02, 0.0), hi(0.03, 0.02, 0.08);
  if (with_object) {
    AddBoxSurface(lo, hi, 0.0025, &pts);
    // Clutter near the table's edge, far from the focus.
    AddBoxSurface(Eigen::Vector3d(0.18, 0.18, 0.0), Eigen::Vector3d(0.23, 0.23, 0.05), 0.0025,
                  &pts);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.25f, 0.25f), h(0.01f, 0.2f);
  for (int i = 0; i < 300; ++i) pts.emplace_back(u(rng), u(rng), h(rng));
  s.cloud_W = PointCloud::Unorganized(std::move(pts), "W");
  s.cameras_W = CirclingCameras(Eigen::Vector3d(0, 0, 0.04), 0.35, 0.3, 12);
  s.box_W.X_FB.translation() = 0.5 * (lo + hi);
  s.box_W.size_m = hi - lo;
  return s;
}

}  // namespace graspd::testing
