#include "core/scene/ray_cast.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace graspd::scene {
namespace {

void KeepNearest(std::optional<Hit>& best, double t, const Eigen::Vector3d& normal_W) {
  if (!best || t < best->t) best = Hit{t, normal_W};
}

}  // namespace

std::optional<Hit> IntersectTableTop(const Ray& ray, const Eigen::Vector2d& centre_W,
                                     const Eigen::Vector2d& half_size_m, double height_m,
                                     double t_min) {
  // Only rays travelling downwards see the top face.
  if (ray.direction_W.z() >= 0.0) return std::nullopt;
  const double t = (height_m - ray.origin_W.z()) / ray.direction_W.z();
  if (t <= t_min) return std::nullopt;
  const Eigen::Vector3d p = ray.At(t);
  if (std::abs(p.x() - centre_W.x()) > half_size_m.x() ||
      std::abs(p.y() - centre_W.y()) > half_size_m.y()) {
    return std::nullopt;
  }
  return Hit{t, Eigen::Vector3d::UnitZ()};
}

std::optional<Hit> IntersectStandingBox(const Ray& ray, const Eigen::Vector2d& centre_W,
                                        double yaw_rad, const Eigen::Vector3d& size_m,
                                        double t_min) {
  // Slab test in the box frame B (origin at the box centre, axes along edges).
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d p_WBo(centre_W.x(), centre_W.y(), 0.5 * size_m.z());
  const Eigen::Vector3d o_B = R_WB.transpose() * (ray.origin_W - p_WBo);
  const Eigen::Vector3d d_B = R_WB.transpose() * ray.direction_W;
  const Eigen::Vector3d half = 0.5 * size_m;
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  double enter_sign = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d_B[axis]) < 1e-15) {
      if (std::abs(o_B[axis]) > half[axis]) return std::nullopt;
      continue;
    }
    double t0 = (-half[axis] - o_B[axis]) / d_B[axis];
    double t1 = (half[axis] - o_B[axis]) / d_B[axis];
    // Entering through the face whose outward normal opposes the direction.
    const double sign = d_B[axis] > 0.0 ? -1.0 : 1.0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_enter) {
      t_enter = t0;
      enter_axis = axis;
      enter_sign = sign;
    }
    t_exit = std::min(t_exit, t1);
  }
  if (enter_axis < 0 || t_enter > t_exit || t_enter <= t_min) return std::nullopt;
  Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
  n_B[enter_axis] = enter_sign;
  return Hit{t_enter, R_WB * n_B};
}

std::optional<Hit> IntersectUprightCylinder(const Ray& ray, const Eigen::Vector2d& centre_W,
                                            double radius_m, double height_m, double t_min) {
  std::optional<Hit> best;
  const Eigen::Vector2d o(ray.origin_W.x() - centre_W.x(), ray.origin_W.y() - centre_W.y());
  const Eigen::Vector2d d(ray.direction_W.x(), ray.direction_W.y());
  // Lateral surface: |o + t d|^2 = r^2, entering root only (smaller t).
  const double a = d.squaredNorm();
  if (a > 1e-18) {
    const double b = 2.0 * o.dot(d);
    const double c = o.squaredNorm() - radius_m * radius_m;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);
      const double z = ray.origin_W.z() + t * ray.direction_W.z();
      if (t > t_min && z >= 0.0 && z <= height_m) {
        const Eigen::Vector2d radial = (o + t * d) / radius_m;
        KeepNearest(best, t, Eigen::Vector3d(radial.x(), radial.y(), 0.0));
      }
    }
  }
  // Caps: the top seen from above, the bottom from below.
  if (std::abs(ray.direction_W.z()) > 1e-15) {
    const bool downwards = ray.direction_W.z() < 0.0;
    const double cap_z = downwards ? height_m : 0.0;
    const double t = (cap_z - ray.origin_W.z()) / ray.direction_W.z();
    if (t > t_min && (o + t * d).squaredNorm() <= radius_m * radius_m) {
      KeepNearest(best, t, Eigen::Vector3d(0.0, 0.0, downwards ? 1.0 : -1.0));
    }
  }
  return best;
}

std::optional<Hit> IntersectSphere(const Ray& ray, const Eigen::Vector3d& centre_W, double radius_m,
                                   double t_min) {
  const Eigen::Vector3d oc = ray.origin_W - centre_W;
  const double a = ray.direction_W.squaredNorm();
  const double b = 2.0 * oc.dot(ray.direction_W);
  const double c = oc.squaredNorm() - radius_m * radius_m;
  const double disc = b * b - 4.0 * a * c;
  if (a < 1e-18 || disc < 0.0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t <= t_min) return std::nullopt;
  return Hit{t, (ray.At(t) - centre_W) / radius_m};
}

}  // namespace graspd::scene
