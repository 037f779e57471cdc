#pragma once
// Independent checks of returned grasps and hand-built scenes for the
// antipodal sampler's tests. They rebuild the hand's boxes from Grasp and
// Gripper alone (frame of core/grasp/grasp.h: fingers over z in
// [-finger_depth, 0], inner faces at x = ±opening / 2), not from the
// sampler's internals.

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd::testing {

// Box in the grasp frame: centre and half extents.
struct HandBox {
  Eigen::Vector3d centre_G, half_G;
};

inline std::vector<HandBox> FingerBoxes(const Grasp& g, const Gripper& gripper) {
  const double x = g.opening_m / 2 + gripper.finger_thickness_m / 2;
  const Eigen::Vector3d half(gripper.finger_thickness_m / 2, gripper.finger_width_m / 2,
                             gripper.finger_depth_m / 2);
  return {{{-x, 0, -gripper.finger_depth_m / 2}, half},
          {{x, 0, -gripper.finger_depth_m / 2}, half}};
}

// Lowest signed distance of a box's corners above `plane`.
inline double LowestAbove(const Grasp& g, const HandBox& box, const Plane& plane) {
  double lowest = 1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner_G(box.centre_G.x() + ((c & 1) ? 1 : -1) * box.half_G.x(),
                                   box.centre_G.y() + ((c & 2) ? 1 : -1) * box.half_G.y(),
                                   box.centre_G.z() + ((c & 4) ? 1 : -1) * box.half_G.z());
    lowest = std::min(lowest, plane.SignedDistance(g.X_FG * corner_G));
  }
  return lowest;
}

inline bool InBox(const Grasp& g, const HandBox& box, const Eigen::Vector3f& p_F) {
  const Eigen::Vector3d p_G = g.X_FG.inverse() * p_F.cast<double>();
  return ((p_G - box.centre_G).cwiseAbs().array() <= box.half_G.array()).all();
}

// Points of `cloud` between the fingers (the closing region at the grasp's opening).
inline HandBox ClosingRegion(const Grasp& g, const Gripper& gripper) {
  return {{0, 0, -gripper.finger_depth_m / 2},
          {g.opening_m / 2, gripper.finger_width_m / 2, gripper.finger_depth_m / 2}};
}

inline int PointsInClosingRegion(const Grasp& g, const Gripper& gripper,
                                 const std::vector<Eigen::Vector3f>& points) {
  int n = 0;
  for (const auto& p : points) n += IsFinite(p) && InBox(g, ClosingRegion(g, gripper), p);
  return n;
}

// Extent along the closing axis of the points between the fingers (0 if none).
inline double ExtentInClosingRegion(const Grasp& g, const Gripper& gripper,
                                    const std::vector<Eigen::Vector3f>& points) {
  double lo = 1e9, hi = -1e9;
  for (const auto& p : points) {
    if (!IsFinite(p) || !InBox(g, ClosingRegion(g, gripper), p)) continue;
    const double x = (g.X_FG.inverse() * p.cast<double>()).x();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi >= lo ? hi - lo : 0.0;
}

// Points of `points` inside the finger boxes shrunk by `shrink_m` on every
// side (the sampler sees voxel centroids, which sit up to about half a voxel
// from the raw points).
inline int PointsInFingers(const Grasp& g, const Gripper& gripper,
                           const std::vector<Eigen::Vector3f>& points, double shrink_m = 0.0) {
  int n = 0;
  for (HandBox box : FingerBoxes(g, gripper)) {
    box.half_G = (box.half_G.array() - shrink_m).cwiseMax(0.0);
    for (const auto& p : points) n += IsFinite(p) && InBox(g, box, p);
  }
  return n;
}

// The fingertip segment (z = 0, x from -opening/2 to +opening/2) starts and
// ends outside the solid and passes through it: the jaws straddle the object.
inline bool JawsStraddle(const Grasp& g, const std::function<bool(const Eigen::Vector3d&)>& inside,
                         double depth_G = 0.0) {
  const double half = g.opening_m / 2;
  auto at = [&](double x) { return g.X_FG * Eigen::Vector3d(x, 0, depth_G); };
  if (inside(at(-half)) || inside(at(half))) return false;
  for (int i = 1; i < 100; ++i) {
    if (inside(at(-half + 2 * half * i / 100.0))) return true;
  }
  return false;
}

// A rotation with orthonormal, right-handed columns.
inline bool IsRotation(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-4 &&
         std::abs(r.determinant() - 1) < 1e-4;
}

// --- Hand-built scenes (metres; z up, the support plane z = 0).

inline void AddNoise(std::vector<Eigen::Vector3f>* pts, float sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, sigma);
  for (auto& p : *pts) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
}

// The surface of an axis-aligned box [lo, hi] on a `step` grid; the bottom
// face is left out when `bottom` is false (it stands on the table).
inline std::vector<Eigen::Vector3f> BoxSurface(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                                               float step, bool bottom = false) {
  std::vector<Eigen::Vector3f> pts;
  auto count = [&](int axis) { return static_cast<int>(std::round((hi[axis] - lo[axis]) / step)); };
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if (axis == 2 && side == 0 && !bottom) continue;
      for (int i = 0; i <= count(a); ++i) {
        for (int j = 0; j <= count(b); ++j) {
          Eigen::Vector3f p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[a] = lo[a] + (hi[a] - lo[a]) * i / count(a);
          p[b] = lo[b] + (hi[b] - lo[b]) * j / count(b);
          pts.push_back(p);
        }
      }
    }
  }
  return pts;
}

// A vertical cylinder (axis z through (cx, cy)) from z = 0 to `height`, side
// and top cap.
inline std::vector<Eigen::Vector3f> CylinderSurface(float cx, float cy, float radius, float height,
                                                    float step) {
  std::vector<Eigen::Vector3f> pts;
  const int around = static_cast<int>(std::round(2 * 3.14159265f * radius / step));
  for (int k = 0; k < around; ++k) {
    const float t = 2 * 3.14159265f * k / around;
    for (float z = 0; z <= height + 1e-6f; z += step) {
      pts.emplace_back(cx + radius * std::cos(t), cy + radius * std::sin(t), z);
    }
  }
  for (float x = -radius; x <= radius; x += step) {
    for (float y = -radius; y <= radius; y += step) {
      if (x * x + y * y < radius * radius) pts.emplace_back(cx + x, cy + y, height);
    }
  }
  return pts;
}

// A square patch of the table z = 0 around the origin.
inline std::vector<Eigen::Vector3f> TablePatch(float half, float step) {
  std::vector<Eigen::Vector3f> pts;
  for (float x = -half; x <= half; x += step) {
    for (float y = -half; y <= half; y += step) pts.emplace_back(x, y, 0.0f);
  }
  return pts;
}

}  // namespace graspd::testing
