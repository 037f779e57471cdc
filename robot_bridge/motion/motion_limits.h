#pragma once
// The bridge's motion safety checks (docs/architecture.md, robot_bridge/):
// every trajectory is checked
// here before it reaches an ArmController, and a request that fails is refused
// with INVALID_ARGUMENT naming the offending element ("trajectory[12].qd[3]")
// and why ("joint speed 3.5 rad/s above the cap 1.0 rad/s"). Two levels of
// caps: the controller's hard limits (kUrHardCaps) and a per-cell MotionCaps;
// the tighter of the two applies, and a cell cap above the hard limit is an
// error at configuration time. Frames: cell W, arm base B (X_WBase), flange F,
// tool centre T (between the fingertips; axes as the grasp frame: +z approach
// out of the flange, +x closing). Radians, metres, seconds. Pure functions,
// thread-safe.

#include <optional>
#include <string>
#include <vector>

#include "core/arms/ur5_kinematics.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd {

struct MotionCaps {
  double max_joint_speed_rad_s = 3.14;
  double max_joint_accel_rad_s2 = 40;
  double max_tool_speed_m_s = 3.0;
};

// The UR5's own limits (the controller's joint speed and acceleration limits,
// its tool speed limit).
inline constexpr MotionCaps kUrHardCaps{};

// Componentwise minimum.
MotionCaps TighterCaps(const MotionCaps& a, const MotionCaps& b);

// A box fixed to the tool frame T: a part of the gripper or the object it
// holds. Its 8 corners are checked like the tool centre.
struct ToolPart {
  std::string name;              // in messages: "gripper body", "finger", "held object"
  Pose X_TP = Pose::Identity();  // the box centre and axes in T
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // full edge lengths, >= 0
  // A held object may rest on the table where it was picked and placed: it is
  // checked against the table top itself (less kRestingToleranceM), not the clearance.
  bool rests_on_table = false;
};

// How far a held object's box (an estimate from the cloud) may dip into the table top.
inline constexpr double kRestingToleranceM = 0.005;
// The first waypoint of an executed trajectory is at most this far from the
// arm's joints (per joint).
inline constexpr double kTrajectoryStartToleranceRad = 1e-3;

struct ArmSafetyConfig {
  Pose X_WBase = Pose::Identity();
  UrJointLimits joint_limits;  // the cell's (within the UR5's own, UrJointLimits{})
  AxisAlignedBox workspace_W;  // the tool centre and every tool part must stay inside
  double table_height_W_m = 0.0;
  double table_clearance_m = 0.01;
  Pose X_FT = Pose::Identity();  // tool centre in the flange frame
  // Gripper body, fingers (and, while one is held, the object): checked along
  // the whole path with the tool centre. Empty = the tool centre only.
  std::vector<ToolPart> tool_parts;
  MotionCaps cell_caps;
  UrDhParameters dh = UrDhParameters::Ur5();
};

// Config-time validation: finite rigid poses, min_q < max_q within the UR5's
// own joint ranges, a non-empty workspace box, clearance >= 0, tool parts with
// finite rigid poses and sizes >= 0, and cell caps positive and not above `hard`
// (field "cell_caps.max_joint_speed_rad_s": "1.5 rad/s above the hard limit").
MaybeError CheckArmSafetyConfig(const ArmSafetyConfig& config,
                                const MotionCaps& hard = kUrHardCaps);
// The caps that apply: the tighter of `hard` and the cell's.
MotionCaps EffectiveCaps(const ArmSafetyConfig& config, const MotionCaps& hard = kUrHardCaps);

// Finite, with an orthonormal right-handed rotation (within 1e-6).
MaybeError CheckPose(const Pose& X, const std::string& field);
// Finite and of unit norm (within 1e-6), as poses arrive on the wire.
MaybeError CheckUnitQuaternion(const Eigen::Quaterniond& q, const std::string& field);

// 0 < speed_scale <= 1 (a fraction of the caps); above 1 asks for more than
// the caps allow and is refused.
MaybeError CheckSpeedRequest(double speed_scale, const std::string& field = "speed_scale");

// A tool-centre position p_W inside the workspace box and at least
// table_clearance_m above the table; `where` prefixes the message.
MaybeError CheckToolCentre(const ArmSafetyConfig& config, const Eigen::Vector3d& p_W,
                           const std::string& field, const std::string& where = "");

// The tool centre pose in W for joints q.
Pose ToolPoseInWorld(const ArmSafetyConfig& config, const JointVector& q);

// Every corner of every tool part for the tool pose X_WT inside the workspace
// box and above the table (+ clearance unless the part rests on the table);
// the message names the part and the corner.
MaybeError CheckToolParts(const ArmSafetyConfig& config, const Pose& X_WT, const std::string& field,
                          const std::string& where = "");

// Every check a trajectory must pass before execution: at least one waypoint,
// finite values, strictly increasing times (from >= 0), joints within limits,
// the waypoint speeds qd and the finite-difference joint speeds and
// accelerations (starting and ending at the given qd) within `caps`, the
// tool-centre speed (from FK) within caps, and the tool centre and every
// corner of every tool part inside the workspace box and above table +
// clearance at every waypoint and at samples interpolated between them (linear
// in joints, at most 0.01 rad apart). When q_current is given, the first
// waypoint must be the arm's current joints (within
// kTrajectoryStartToleranceRad), so nothing jumps unchecked. `caps` should be
// EffectiveCaps(config) (or tighter).
MaybeError CheckTrajectory(const JointTrajectory& trajectory, const ArmSafetyConfig& config,
                           const MotionCaps& caps,
                           const std::optional<JointVector>& q_current = std::nullopt,
                           const std::string& field = "trajectory");

}  // namespace graspd
