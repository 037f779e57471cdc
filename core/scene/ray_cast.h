#pragma once
// Ray-primitive intersections for the synthetic scene, all in one frame W
// (z up, the table top at z = 0). Each function returns the smallest ray
// parameter t > t_min at which `ray` enters the primitive's surface, and the
// outward unit normal there, or std::nullopt on a miss. Directions need not be
// unit: t is in units of |direction|. Pure functions; thread-safe.

#include <optional>

#include <Eigen/Core>

namespace graspd::scene {

struct Ray {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d At(double t) const { return origin_W + t * direction_W; }
};

struct Hit {
  double t = 0.0;
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
};

// The rectangle z = height_m, |x - centre.x| <= half.x, |y - centre.y| <= half.y,
// seen from above (rays from below pass through).
std::optional<Hit> IntersectTableTop(const Ray& ray, const Eigen::Vector2d& centre_W,
                                     const Eigen::Vector2d& half_size_m, double height_m,
                                     double t_min = 1e-9);

// A box standing on z = 0: footprint centred at centre_W, rotated by yaw_rad
// about +z, full edge lengths size_m (x, y along the yawed axes, z height).
std::optional<Hit> IntersectStandingBox(const Ray& ray, const Eigen::Vector2d& centre_W,
                                        double yaw_rad, const Eigen::Vector3d& size_m,
                                        double t_min = 1e-9);

// An upright closed cylinder on z = 0 (axis through centre_W along +z).
std::optional<Hit> IntersectUprightCylinder(const Ray& ray, const Eigen::Vector2d& centre_W,
                                            double radius_m, double height_m, double t_min = 1e-9);

std::optional<Hit> IntersectSphere(const Ray& ray, const Eigen::Vector3d& centre_W, double radius_m,
                                   double t_min = 1e-9);

}  // namespace graspd::scene
