#pragma once
// The bridge's cell file (YAML): which robot it is, where graspd is, and per
// arm its base pose, controller ports, external-control ports, gripper and
// limits. Units: metres, radians (angles in the file are degrees where the key
// says _deg). Every key has a default except robot_name and arms; see
// robot_bridge/bridge/cell.example.yaml. Plain value type.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd::bridge {

struct ArmCellConfig {
  std::string name;
  std::string model = "ur5";  // "ur5" or "ur5e" (kinematics)
  Pose X_WBase = Pose::Identity();
  // The controller (Universal Robots).
  std::string controller_host = "127.0.0.1";
  std::uint16_t rtde_port = 30004;
  std::uint16_t dashboard_port = 29999;
  std::uint16_t script_port = 30002;  // secondary interface: takes the control script
  // External control: where the bridge listens and the robot connects back.
  std::string listen_host = "127.0.0.1";
  std::string robot_reachable_host = "127.0.0.1";
  std::uint16_t reverse_port = 50001;
  std::uint16_t trajectory_port = 50003;
  std::uint16_t script_command_port = 50004;
  // The program's reverse-socket read timeout: above kKeepalivePeriodMs and at
  // most the cell's max_watchdog_ms.
  int watchdog_ms = 100;
  // Whether the bridge may power this arm on and release its brakes when a
  // job chooses it (false: an arm that is not RUNNING fails the job).
  bool auto_enable = false;
  // Gripper.
  std::string gripper_type = "onrobot_rg6";
  std::string gripper_host = "127.0.0.1";
  std::uint16_t gripper_port = 0;  // 0 = the protocol's port
  double tcp_offset_m = 0.20;      // flange to the fingertip centre, along the flange z
  // The gripper's envelope, checked along every path with the tool centre:
  // the body's cross-section (x closing, y) from the flange to the finger
  // roots, and each finger (thickness along x, width along y, length along z,
  // its tip at the tool centre) at the gripper's widest opening.
  Eigen::Vector2d body_size_m{0.09, 0.07};
  Eigen::Vector3d finger_size_m{0.02, 0.03, 0.06};
  // Limits of this cell (tighter than the controller's hard limits).
  AxisAlignedBox workspace_W{{-1.0, -1.0, -0.05}, {1.0, 1.0, 1.0}};
  double max_joint_speed_rad_s = 1.0;
  double max_joint_accel_rad_s2 = 8.0;
  double max_tool_speed_m_s = 0.5;
  JointVector home_q{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  // The cell's joint limits (rad), within the UR5's own (the defaults).
  JointVector min_q_rad{-6.2832, -6.2832, -3.1416, -6.2832, -6.2832, -6.2832};
  JointVector max_q_rad{6.2832, 6.2832, 3.1416, 6.2832, 6.2832, 6.2832};
};

// How often the bridge's keepalive reaches the robot program
// (ExternalControlConfig::keepalive_period, set from this): a watchdog must be longer.
inline constexpr int kKeepalivePeriodMs = 20;
// Bounds of the cell's own maxima.
inline constexpr int kWatchdogCeilingMs = 5'000;
inline constexpr int kHeartbeatTimeoutCeilingMs = 60'000;

// TLS towards graspd (graspd_tls: in the cell file). Any key set = TLS.
struct GraspdTlsConfig {
  std::string ca_file;      // PEM roots for graspd's certificate; "" = system roots
  std::string cert_file;    // PEM client certificate (graspd with tls.client_ca_file)
  std::string key_file;     // PEM key of cert_file
  std::string server_name;  // name checked against graspd's certificate; "" = the host
  bool enabled() const {
    return !ca_file.empty() || !cert_file.empty() || !key_file.empty() || !server_name.empty();
  }
};

struct CellConfig {
  std::string robot_name;
  std::string frame_id = "cell";
  std::string graspd_address = "127.0.0.1:50051";
  GraspdTlsConfig graspd_tls;
  std::string graspd_token_file;    // file holding this bridge's token (role bridge); "" = none
  double table_height_m = 0.0;      // cell frame z of the table top
  double table_clearance_m = 0.01;  // the tool centre stays this far above it
  int heartbeat_period_ms = 200;    // bridge → graspd; at most max_heartbeat_timeout_ms / 2
  // The longest silence of graspd the bridge waits out before it holds the
  // arms: graspd's announced heartbeat_timeout_ms is clamped to it
  // (EffectiveHeartbeatTimeoutMs). In [2 × heartbeat_period_ms, 60000].
  int max_heartbeat_timeout_ms = 2'000;
  // The largest arms[].external_control.watchdog_ms allowed; in (20, 5000].
  int max_watchdog_ms = 500;
  int reconnect_backoff_ms = 500;  // between Attach attempts
  int state_period_ms = 100;       // arm states → graspd
  double default_speed_scale = 0.5;
  double lift_m = 0.10;
  double pregrasp_m = 0.08;
  std::vector<ArmCellConfig> arms;
};

// INVALID_ARGUMENT naming the key ("arms[1].watchdog_ms") and why.
Result<CellConfig> ParseCellConfig(const std::string& yaml_text);
// NOT_FOUND for a missing file, then as ParseCellConfig.
Result<CellConfig> LoadCellConfig(const std::string& path);
MaybeError ValidateCellConfig(const CellConfig& config);

// How long graspd may stay silent before the bridge holds the arms: the
// heartbeat_timeout_ms graspd announced (0 = none: the cell's maximum),
// clamped to [2 × heartbeat_period_ms, max_heartbeat_timeout_ms]. *clamped
// (when given) tells whether graspd asked for more than the cell allows.
int EffectiveHeartbeatTimeoutMs(const CellConfig& cell, std::uint64_t announced_ms,
                                bool* clamped = nullptr);

}  // namespace graspd::bridge
