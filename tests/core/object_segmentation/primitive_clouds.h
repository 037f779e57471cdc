#pragma once
// Hand-built primitives with known answers for the object_segmentation tests:
// planes, cylinders, spheres and boxes sampled on a grid (about one point per
// `spacing`), with seeded Gaussian noise on every coordinate. Frame F is a
// world-like frame: +z up, the sensor above and in front of the scene.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/cloud/point_cloud.h"

namespace graspd::testing {

inline const Eigen::Vector3d kSensor_F(0.0, -0.8, 0.8);
inline const Eigen::Vector3d kUp_F = Eigen::Vector3d::UnitZ();

class NoisyPoints {
 public:
  explicit NoisyPoints(std::uint32_t seed, double sigma_m = 0.002)
      : rng_(seed), noise_(0, sigma_m) {}

  void Add(const Eigen::Vector3d& p) {
    points_.emplace_back(static_cast<float>(p.x() + noise_(rng_)),
                         static_cast<float>(p.y() + noise_(rng_)),
                         static_cast<float>(p.z() + noise_(rng_)));
  }

  // A w x h rectangle centred at `center`, spanned by unit `u` and `v`.
  void AddRectangle(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                    const Eigen::Vector3d& v, double w, double h, double spacing) {
    for (double a = -w / 2; a <= w / 2 + 1e-9; a += spacing) {
      for (double b = -h / 2; b <= h / 2 + 1e-9; b += spacing) Add(center + a * u + b * v);
    }
  }

  // The lateral surface of a cylinder (axis +z from `base`, `height`),
  // the half facing `viewer` only, as a depth sensor sees it.
  void AddCylinderSide(const Eigen::Vector3d& base, double radius, double height, double spacing,
                       const Eigen::Vector3d& viewer) {
    const double step = spacing / radius;
    for (double t = 0; t < 2 * std::numbers::pi; t += step) {
      const Eigen::Vector3d radial(std::cos(t), std::sin(t), 0.0);
      for (double z = 0; z <= height + 1e-9; z += spacing) {
        const Eigen::Vector3d p = base + radius * radial + Eigen::Vector3d(0, 0, z);
        if (radial.dot(viewer - p) > 0) Add(p);
      }
    }
  }

  // The hemisphere of a sphere facing `viewer`.
  void AddSphereCap(const Eigen::Vector3d& center, double radius, double spacing,
                    const Eigen::Vector3d& viewer) {
    const double step = spacing / radius;
    for (double polar = step / 2; polar < std::numbers::pi; polar += step) {
      const int ring = std::max(1, static_cast<int>(2 * std::numbers::pi * std::sin(polar) / step));
      for (int k = 0; k < ring; ++k) {
        const double az = 2 * std::numbers::pi * k / ring;
        const Eigen::Vector3d n(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az),
                                std::cos(polar));
        if (n.dot(viewer - center) > 0) Add(center + radius * n);
      }
    }
  }

  // A box standing on z = base.z(): its top and the faces towards -y and +x.
  void AddBox(const Eigen::Vector3d& base, double sx, double sy, double sz, double spacing) {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                          z = Eigen::Vector3d::UnitZ();
    AddRectangle(base + Eigen::Vector3d(0, 0, sz), x, y, sx, sy, spacing);
    AddRectangle(base + Eigen::Vector3d(0, -sy / 2, sz / 2), x, z, sx, sz, spacing);
    AddRectangle(base + Eigen::Vector3d(sx / 2, 0, sz / 2), y, z, sy, sz, spacing);
  }

  // Uniform clutter in an axis-aligned box.
  void AddUniform(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int count) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < count; ++i) {
      Add(lo + (hi - lo).cwiseProduct(Eigen::Vector3d(unit(rng_), unit(rng_), unit(rng_))));
    }
  }

  std::size_t size() const { return points_.size(); }
  PointCloud Cloud() const { return PointCloud::Unorganized(points_, "F"); }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
  std::vector<Eigen::Vector3f> points_;
};

inline double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

// Angle between two lines (directions up to sign).
inline double LineAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return std::acos(c) * 180.0 / std::numbers::pi;
}

}  // namespace graspd::testing
