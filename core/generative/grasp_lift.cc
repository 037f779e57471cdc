#include "core/generative/grasp_lift.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace graspd {

std::optional<Grasp> LiftImageGrasp(const ImageGrasp& g, const DepthImage& depth,
                                    const PinholeIntrinsics& k, const Gripper& gripper) {
  const int uc = static_cast<int>(std::lround(g.center_u_px));
  const int vc = static_cast<int>(std::lround(g.center_v_px));
  std::vector<float> near;
  for (int v = vc - 2; v <= vc + 2; ++v) {
    for (int u = uc - 2; u <= uc + 2; ++u) {
      if (u < 0 || v < 0 || u >= static_cast<int>(depth.width_px) ||
          v >= static_cast<int>(depth.height_px)) {
        continue;
      }
      const float z = depth.at(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v));
      if (std::isfinite(z) && z > 0) near.push_back(z);
    }
  }
  if (near.empty()) return std::nullopt;
  std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
  const double z = near[near.size() / 2];

  const Eigen::Vector3d p_CG((g.center_u_px - k.cx_px) * z / k.fx_px,
                             (g.center_v_px - k.cy_px) * z / k.fy_px, z);
  // Half the opening as an image vector, then at depth z.
  const Eigen::Vector3d half_C(0.5 * g.width_px * std::cos(g.angle_rad) * z / k.fx_px,
                               0.5 * g.width_px * std::sin(g.angle_rad) * z / k.fy_px, 0.0);
  const double opening = std::max(2.0 * half_C.norm(), gripper.min_opening_m);
  if (opening > gripper.max_opening_m) return std::nullopt;
  const Eigen::Vector3d z_axis = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x_axis =
      half_C.norm() > 1e-12 ? Eigen::Vector3d(half_C.normalized())
                            : Eigen::Vector3d(std::cos(g.angle_rad), std::sin(g.angle_rad), 0);
  Grasp grasp;
  grasp.X_FG.linear().col(0) = x_axis;
  grasp.X_FG.linear().col(1) = z_axis.cross(x_axis);
  grasp.X_FG.linear().col(2) = z_axis;
  grasp.X_FG.translation() = p_CG;
  grasp.opening_m = opening;
  grasp.force_n = gripper.max_force_n;
  grasp.approach = ApproachKind::kTop;
  grasp.image_grasp = g;
  return grasp;
}

}  // namespace graspd
