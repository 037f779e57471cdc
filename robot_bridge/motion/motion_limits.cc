#include "robot_bridge/motion/motion_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace graspd {
namespace {

// Rounding slack on the caps: a planner that hits a cap exactly must pass.
constexpr double kCapSlack = 1e-6;
constexpr double kInterpolationStepRad = 0.01;

std::string Format(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, a, b, c, d);
  return buf;
}

std::string Indexed(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

std::string Point(const Eigen::Vector3d& p) {
  return Format("(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
}

bool Above(double value, double cap) { return value > cap * (1.0 + kCapSlack) + 1e-12; }

MaybeError CheckCap(double value, double hard, const std::string& field, const char* unit) {
  if (!std::isfinite(value) || value <= 0) {
    return InvalidArgument(field, "must be a positive number");
  }
  if (value > hard) {
    return InvalidArgument(
        field, Format("%g ", value) + unit + Format(" above the hard limit %g ", hard) + unit);
  }
  return std::nullopt;
}

MaybeError CheckToolPosition(const ArmSafetyConfig& config, const JointVector& q,
                             const std::string& field, const std::string& where) {
  const Pose X_WT = ToolPoseInWorld(config, q);
  if (MaybeError e = CheckToolCentre(config, X_WT.translation(), field, where)) return e;
  return CheckToolParts(config, X_WT, field, where);
}

MaybeError CheckWaypointValues(const JointTrajectory& trajectory, const ArmSafetyConfig& config,
                               const MotionCaps& caps, const std::string& field) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const JointTrajectoryPoint& point = trajectory[i];
    const std::string at = Indexed(field, i);
    if (!std::isfinite(point.time_from_start_s) || point.time_from_start_s < 0) {
      return InvalidArgument(at + ".time_from_start_s", "must be a finite time >= 0");
    }
    if (i > 0 && !(point.time_from_start_s > trajectory[i - 1].time_from_start_s)) {
      return InvalidArgument(at + ".time_from_start_s",
                             Format("%.6f s not after the previous waypoint's %.6f s",
                                    point.time_from_start_s, trajectory[i - 1].time_from_start_s));
    }
    for (int j = 0; j < 6; ++j) {
      const std::string q_field = Indexed(at + ".q", j);
      const std::string qd_field = Indexed(at + ".qd", j);
      if (!std::isfinite(point.q[j])) return InvalidArgument(q_field, "not a finite angle");
      if (!std::isfinite(point.qd[j])) return InvalidArgument(qd_field, "not a finite speed");
      if (point.q[j] < config.joint_limits.min_q[j] || point.q[j] > config.joint_limits.max_q[j]) {
        return InvalidArgument(
            q_field, Format("joint at %.4f rad outside its limits [%.4f, %.4f]", point.q[j],
                            config.joint_limits.min_q[j], config.joint_limits.max_q[j]));
      }
      if (Above(std::abs(point.qd[j]), caps.max_joint_speed_rad_s)) {
        return InvalidArgument(qd_field, Format("joint speed %.3f rad/s above the cap %.3f rad/s",
                                                std::abs(point.qd[j]), caps.max_joint_speed_rad_s));
      }
    }
  }
  return std::nullopt;
}

// Joint speed and acceleration from finite differences; tool speed from FK.
MaybeError CheckDerivatives(const JointTrajectory& trajectory, const ArmSafetyConfig& config,
                            const MotionCaps& caps, const std::string& field) {
  const std::size_t n = trajectory.size();
  // Segment k joins waypoints k-1 and k; v[k] its mean joint speed. The
  // boundary speeds are the first and last waypoints' qd.
  std::vector<JointVector> v(n + 1);
  std::vector<double> mid_time(n + 1);
  v[0] = trajectory.front().qd;
  mid_time[0] = trajectory.front().time_from_start_s;
  v[n] = trajectory.back().qd;
  mid_time[n] = trajectory.back().time_from_start_s;
  Eigen::Vector3d p_prev = ToolPoseInWorld(config, trajectory.front().q).translation();
  for (std::size_t k = 1; k < n; ++k) {
    const JointTrajectoryPoint& a = trajectory[k - 1];
    const JointTrajectoryPoint& b = trajectory[k];
    const double dt = b.time_from_start_s - a.time_from_start_s;
    mid_time[k] = 0.5 * (a.time_from_start_s + b.time_from_start_s);
    for (int j = 0; j < 6; ++j) {
      v[k][j] = (b.q[j] - a.q[j]) / dt;
      if (Above(std::abs(v[k][j]), caps.max_joint_speed_rad_s)) {
        return InvalidArgument(
            Indexed(Indexed(field, k) + ".qd", j),
            Format("joint speed %.3f rad/s (from the waypoints) above the cap %.3f rad/s",
                   std::abs(v[k][j]), caps.max_joint_speed_rad_s));
      }
    }
    const Eigen::Vector3d p = ToolPoseInWorld(config, b.q).translation();
    const double tool_speed = (p - p_prev).norm() / dt;
    if (Above(tool_speed, caps.max_tool_speed_m_s)) {
      return InvalidArgument(Indexed(field, k), Format("tool speed %.3f m/s above the cap %.3f m/s",
                                                       tool_speed, caps.max_tool_speed_m_s));
    }
    p_prev = p;
  }
  for (std::size_t k = 1; k <= n; ++k) {
    const double dt = mid_time[k] - mid_time[k - 1];
    if (dt <= 0) continue;  // a one-waypoint trajectory
    for (int j = 0; j < 6; ++j) {
      const double accel = std::abs(v[k][j] - v[k - 1][j]) / dt;
      if (Above(accel, caps.max_joint_accel_rad_s2)) {
        return InvalidArgument(Indexed(Indexed(field, k - 1) + ".q", j),
                               Format("joint acceleration %.3f rad/s^2 above the cap %.3f rad/s^2",
                                      accel, caps.max_joint_accel_rad_s2));
      }
    }
  }
  return std::nullopt;
}

MaybeError CheckToolPath(const JointTrajectory& trajectory, const ArmSafetyConfig& config,
                         const std::string& field) {
  if (MaybeError e = CheckToolPosition(config, trajectory.front().q, Indexed(field, 0), "")) {
    return e;
  }
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const JointVector& a = trajectory[k - 1].q;
    const JointVector& b = trajectory[k].q;
    double max_step = 0;
    for (int j = 0; j < 6; ++j) max_step = std::max(max_step, std::abs(b[j] - a[j]));
    const int steps = std::max(1, static_cast<int>(std::ceil(max_step / kInterpolationStepRad)));
    for (int s = 1; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      JointVector q{};
      for (int j = 0; j < 6; ++j) q[j] = a[j] + u * (b[j] - a[j]);
      const std::string where = s == steps ? ""
                                           : "between waypoints " + std::to_string(k - 1) +
                                                 " and " + std::to_string(k) + ": ";
      if (MaybeError e = CheckToolPosition(config, q, Indexed(field, k), where)) return e;
    }
  }
  return std::nullopt;
}

}  // namespace

MaybeError CheckToolCentre(const ArmSafetyConfig& config, const Eigen::Vector3d& p,
                           const std::string& field, const std::string& where) {
  const AxisAlignedBox& box = config.workspace_W;
  if (!p.allFinite()) return InvalidArgument(field, where + "tool centre not finite");
  if ((p.array() < box.min_m.array()).any() || (p.array() > box.max_m.array()).any()) {
    return InvalidArgument(field, where + "tool centre " + Point(p) +
                                      " outside the workspace box " + Point(box.min_m) + " to " +
                                      Point(box.max_m));
  }
  const double floor = config.table_height_W_m + config.table_clearance_m;
  if (p.z() < floor) {
    return InvalidArgument(
        field, where + Format("tool centre at z = %.4f m, below the table "
                              "(%.4f m) + clearance %.4f m",
                              p.z(), config.table_height_W_m, config.table_clearance_m));
  }
  return std::nullopt;
}

MaybeError CheckToolParts(const ArmSafetyConfig& config, const Pose& X_WT, const std::string& field,
                          const std::string& where) {
  const AxisAlignedBox& box = config.workspace_W;
  for (const ToolPart& part : config.tool_parts) {
    const Pose X_WP = X_WT * part.X_TP;
    const double floor = part.rests_on_table ? config.table_height_W_m - kRestingToleranceM
                                             : config.table_height_W_m + config.table_clearance_m;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                                 (corner & 4) ? 1.0 : -1.0);
      const Eigen::Vector3d p = X_WP * (0.5 * sign.cwiseProduct(part.size_m));
      if (!p.allFinite()) return InvalidArgument(field, where + part.name + " not finite");
      if ((p.array() < box.min_m.array()).any() || (p.array() > box.max_m.array()).any()) {
        return InvalidArgument(field, where + part.name + " corner " + Point(p) +
                                          " outside the workspace box " + Point(box.min_m) +
                                          " to " + Point(box.max_m));
      }
      if (p.z() < floor) {
        return InvalidArgument(
            field, where + part.name +
                       (part.rests_on_table
                            ? Format(" corner at z = %.4f m, into the table (%.4f m)", p.z(),
                                     config.table_height_W_m)
                            : Format(" corner at z = %.4f m, below the table (%.4f m) + "
                                     "clearance %.4f m",
                                     p.z(), config.table_height_W_m, config.table_clearance_m)));
      }
    }
  }
  return std::nullopt;
}

MotionCaps TighterCaps(const MotionCaps& a, const MotionCaps& b) {
  return {std::min(a.max_joint_speed_rad_s, b.max_joint_speed_rad_s),
          std::min(a.max_joint_accel_rad_s2, b.max_joint_accel_rad_s2),
          std::min(a.max_tool_speed_m_s, b.max_tool_speed_m_s)};
}

MotionCaps EffectiveCaps(const ArmSafetyConfig& config, const MotionCaps& hard) {
  return TighterCaps(config.cell_caps, hard);
}

MaybeError CheckArmSafetyConfig(const ArmSafetyConfig& config, const MotionCaps& hard) {
  if (MaybeError e = CheckPose(config.X_WBase, "X_WBase")) return e;
  if (MaybeError e = CheckPose(config.X_FT, "X_FT")) return e;
  const UrJointLimits ur5;
  for (int j = 0; j < 6; ++j) {
    const double lo = config.joint_limits.min_q[j], hi = config.joint_limits.max_q[j];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      return InvalidArgument(Indexed("joint_limits", j),
                             Format("limits [%g, %g] are not an interval", lo, hi));
    }
    if (lo < ur5.min_q[j] || hi > ur5.max_q[j]) {
      return InvalidArgument(Indexed("joint_limits", j),
                             Format("limits [%g, %g] rad outside the arm's own [%g, %g] rad", lo,
                                    hi, ur5.min_q[j], ur5.max_q[j]));
    }
  }
  for (std::size_t i = 0; i < config.tool_parts.size(); ++i) {
    const ToolPart& part = config.tool_parts[i];
    const std::string field = Indexed("tool_parts", i);
    if (MaybeError e = CheckPose(part.X_TP, field + ".X_TP")) return e;
    if (!part.size_m.allFinite() || (part.size_m.array() < 0).any()) {
      return InvalidArgument(field + ".size_m", "sizes must be finite and >= 0");
    }
  }
  const AxisAlignedBox& box = config.workspace_W;
  if (!box.min_m.allFinite() || !box.max_m.allFinite() ||
      !(box.min_m.array() < box.max_m.array()).all()) {
    return InvalidArgument("workspace_W", "min must be below max on every axis");
  }
  if (!std::isfinite(config.table_height_W_m)) {
    return InvalidArgument("table_height_W_m", "not finite");
  }
  if (!std::isfinite(config.table_clearance_m) || config.table_clearance_m < 0) {
    return InvalidArgument("table_clearance_m", "must be >= 0");
  }
  if (MaybeError e = CheckCap(config.cell_caps.max_joint_speed_rad_s, hard.max_joint_speed_rad_s,
                              "cell_caps.max_joint_speed_rad_s", "rad/s")) {
    return e;
  }
  if (MaybeError e = CheckCap(config.cell_caps.max_joint_accel_rad_s2, hard.max_joint_accel_rad_s2,
                              "cell_caps.max_joint_accel_rad_s2", "rad/s^2")) {
    return e;
  }
  return CheckCap(config.cell_caps.max_tool_speed_m_s, hard.max_tool_speed_m_s,
                  "cell_caps.max_tool_speed_m_s", "m/s");
}

MaybeError CheckPose(const Pose& X, const std::string& field) {
  if (!X.matrix().allFinite()) return InvalidArgument(field, "pose is not finite");
  const Eigen::Matrix3d R = X.linear();
  const double orthonormal_error =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormal_error > 1e-6 || R.determinant() < 0) {
    return InvalidArgument(field, "rotation is not orthonormal and right-handed");
  }
  const Eigen::RowVector4d last_row = X.matrix().row(3);
  if ((last_row - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 0) {
    return InvalidArgument(field, "not a rigid transform");
  }
  return std::nullopt;
}

MaybeError CheckUnitQuaternion(const Eigen::Quaterniond& q, const std::string& field) {
  if (!q.coeffs().allFinite()) return InvalidArgument(field, "quaternion is not finite");
  if (std::abs(q.norm() - 1.0) > 1e-6) {
    return InvalidArgument(field, Format("quaternion norm %.6f, not 1", q.norm()));
  }
  return std::nullopt;
}

MaybeError CheckSpeedRequest(double speed_scale, const std::string& field) {
  if (!std::isfinite(speed_scale) || speed_scale <= 0) {
    return InvalidArgument(field, "must be a fraction of the caps in (0, 1]");
  }
  if (speed_scale > 1.0) {
    return InvalidArgument(
        field, Format("%.3f asks for more than the caps allow (at most 1)", speed_scale));
  }
  return std::nullopt;
}

Pose ToolPoseInWorld(const ArmSafetyConfig& config, const JointVector& q) {
  return config.X_WBase * UrForwardKinematics(q, config.dh) * config.X_FT;
}

MaybeError CheckTrajectory(const JointTrajectory& trajectory, const ArmSafetyConfig& config,
                           const MotionCaps& caps, const std::optional<JointVector>& q_current,
                           const std::string& field) {
  if (trajectory.empty()) return InvalidArgument(field, "no waypoints");
  if (MaybeError e = CheckWaypointValues(trajectory, config, caps, field)) return e;
  if (q_current) {
    for (int j = 0; j < 6; ++j) {
      const double gap = std::abs(trajectory.front().q[j] - (*q_current)[j]);
      if (!(gap <= kTrajectoryStartToleranceRad)) {
        return InvalidArgument(Indexed(Indexed(field, 0) + ".q", j),
                               Format("starts %.4f rad away from the arm's current joints", gap));
      }
    }
  }
  if (MaybeError e = CheckDerivatives(trajectory, config, caps, field)) return e;
  return CheckToolPath(trajectory, config, field);
}

}  // namespace graspd
