#include <algorithm>
#include <cmath>

#include "core/common/check.h"
#include "sim/render/depth_renderer.h"

namespace graspd::sim {

Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                         const Eigen::Vector3d& up_W) {
  GRASPD_CHECK_MSG(eye_W.allFinite() && target_W.allFinite() && up_W.allFinite(),
                   "LookAt: non-finite input");
  const Eigen::Vector3d view_W = target_W - eye_W;
  GRASPD_CHECK_MSG(view_W.norm() > 1e-12, "LookAt: eye_W == target_W");
  const Eigen::Vector3d z_W = view_W.normalized();
  // Image up is -y_C: y_C is -up_W with its component along the view removed.
  const Eigen::Vector3d up_perp_W = up_W - up_W.dot(z_W) * z_W;
  GRASPD_CHECK_MSG(up_perp_W.norm() > 1e-9 * std::max(1.0, up_W.norm()),
                   "LookAt: up_W is parallel to the viewing direction");
  const Eigen::Vector3d y_W = -up_perp_W.normalized();
  const Eigen::Vector3d x_W = y_W.cross(z_W);  // right-handed: x = y × z
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x_W;
  X_WC.linear().col(1) = y_W;
  X_WC.linear().col(2) = z_W;
  X_WC.translation() = eye_W;
  return X_WC;
}

}  // namespace graspd::sim
