#include "core/completion/support_extrusion.h"

#include <algorithm>
#include <cmath>

#include "core/segmentation/convex_hull_2d.h"

namespace graspd {

ExtrudedSurface ExtrudeToSupport(const std::vector<Eigen::Vector3f>& object_F,
                                 const Plane& support_F, const FreeSpaceMap& free_space,
                                 const SupportExtrusionConfig& config) {
  ExtrudedSurface out;
  const Eigen::Vector3d up = support_F.normal.normalized();
  const Eigen::Vector3d e1 = up.unitOrthogonal();
  const Eigen::Vector3d e2 = up.cross(e1);
  // Each point as (in-plane coordinates, height above the plane).
  std::vector<Eigen::Vector2d> footprint;
  std::vector<double> height;
  footprint.reserve(object_F.size());
  height.reserve(object_F.size());
  double top = 0;
  for (const Eigen::Vector3f& pf : object_F) {
    if (!pf.allFinite()) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    footprint.emplace_back(p.dot(e1), p.dot(e2));
    height.push_back(support_F.SignedDistance(p));
    top = std::max(top, height.back());
  }
  if (footprint.size() < 3 || top <= config.min_height_m) return out;
  const std::vector<Eigen::Vector2d> hull = ConvexHull2d(footprint);
  if (hull.size() < 3) return out;

  double perimeter = 0;
  for (std::size_t i = 0; i < hull.size(); ++i)
    perimeter += (hull[(i + 1) % hull.size()] - hull[i]).norm();
  // A coarser step when the walls would exceed the cap (a large object, a fine step).
  double step = config.step_m;
  const double area = perimeter * (top - config.min_height_m);
  if (area / (step * step) > static_cast<double>(config.max_points)) {
    step = std::sqrt(area / static_cast<double>(config.max_points));
  }

  // The local top of a boundary point: the highest object point within top_radius_m of it.
  const double r2 = config.top_radius_m * config.top_radius_m;
  const auto local_top = [&](const Eigen::Vector2d& q) {
    double h = -1;
    for (std::size_t k = 0; k < footprint.size(); ++k) {
      if ((footprint[k] - q).squaredNorm() <= r2) h = std::max(h, height[k]);
    }
    return h < 0 ? top : h;
  };
  // The plane's point below the origin of (e1, e2): heights are added along `up` from there.
  const Eigen::Vector3d origin = -support_F.d * up / up.squaredNorm();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const double length = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int s = 0; s < n; ++s) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(s) / n);
      const double wall_top = local_top(q);
      const Eigen::Vector3d base = origin + q.x() * e1 + q.y() * e2;
      for (double h = config.min_height_m; h <= wall_top; h += step) {
        ++out.wall_points;
        const Eigen::Vector3d p = base + h * up;
        if (free_space.IsFree(p, config.free_space_tolerance_m)) {
          ++out.carved;
          continue;
        }
        out.hypothesised_F.push_back(p.cast<float>());
      }
    }
  }
  return out;
}

}  // namespace graspd
