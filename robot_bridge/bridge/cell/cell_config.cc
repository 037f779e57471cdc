#include "robot_bridge/bridge/cell/cell_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/arms/ur5_kinematics.h"

namespace graspd::bridge {
namespace {

// Reads `key` of `node` into `out` when present; an error names `field`.
template <typename T>
MaybeError Read(const YAML::Node& node, const char* key, const std::string& field, T& out) {
  const YAML::Node value = node[key];
  if (!value) return std::nullopt;
  try {
    if constexpr (std::is_same_v<T, std::uint16_t>) {
      const int port = value.as<int>();
      if (port < 0 || port > 65535) return InvalidArgument(field, "is not a port (0 to 65535)");
      out = static_cast<std::uint16_t>(port);
    } else {
      out = value.as<T>();
    }
  } catch (const YAML::Exception&) {
    return InvalidArgument(field, "has the wrong type");
  }
  return std::nullopt;
}

MaybeError ReadVector3(const YAML::Node& node, const std::string& field, Eigen::Vector3d& out) {
  if (!node) return std::nullopt;
  if (!node.IsSequence() || node.size() != 3) return InvalidArgument(field, "needs 3 numbers");
  try {
    for (int i = 0; i < 3; ++i) out[i] = node[i].as<double>();
  } catch (const YAML::Exception&) {
    return InvalidArgument(field, "needs 3 numbers");
  }
  return std::nullopt;
}

// A list of exactly N numbers.
template <int N>
MaybeError ReadNumbers(const YAML::Node& node, const std::string& field,
                       Eigen::Matrix<double, N, 1>& out) {
  if (!node) return std::nullopt;
  if (!node.IsSequence() || node.size() != N) {
    return InvalidArgument(field, "needs " + std::to_string(N) + " numbers");
  }
  try {
    for (int i = 0; i < N; ++i) out[i] = node[i].as<double>();
  } catch (const YAML::Exception&) {
    return InvalidArgument(field, "needs " + std::to_string(N) + " numbers");
  }
  return std::nullopt;
}

MaybeError ReadJoints(const YAML::Node& node, const std::string& field, JointVector& out) {
  Eigen::Matrix<double, 6, 1> q;
  for (int i = 0; i < 6; ++i) q[i] = out[i];
  if (MaybeError e = ReadNumbers<6>(node, field, q)) return e;
  for (int i = 0; i < 6; ++i) out[i] = q[i];
  return std::nullopt;
}

MaybeError ReadPose(const YAML::Node& node, const std::string& field, Pose& out) {
  if (!node) return std::nullopt;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), rpy_deg = Eigen::Vector3d::Zero();
  if (MaybeError e = ReadVector3(node["position"], field + ".position", position)) return e;
  if (MaybeError e = ReadVector3(node["rpy_deg"], field + ".rpy_deg", rpy_deg)) return e;
  const Eigen::Vector3d rpy = rpy_deg * (M_PI / 180.0);
  out = Pose::Identity();
  out.translation() = position;
  out.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  return std::nullopt;
}

MaybeError ReadGraspdTls(const YAML::Node& node, GraspdTlsConfig& tls) {
  if (!node) return std::nullopt;
  if (!node.IsMap()) return InvalidArgument("graspd_tls", "must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (key != "ca_file" && key != "cert_file" && key != "key_file" && key != "server_name") {
      return InvalidArgument("graspd_tls." + key,
                             "unknown key (ca_file, cert_file, key_file, server_name)");
    }
  }
  MaybeError e;
  auto read = [&](const char* key, std::string& out) {
    if (!e) e = Read(node, key, std::string("graspd_tls.") + key, out);
    if (!e && node[key] && out.empty())
      e = InvalidArgument(std::string("graspd_tls.") + key, "is empty");
  };
  read("ca_file", tls.ca_file);
  read("cert_file", tls.cert_file);
  read("key_file", tls.key_file);
  read("server_name", tls.server_name);
  if (e) return e;
  if (tls.cert_file.empty() != tls.key_file.empty()) {
    return tls.cert_file.empty()
               ? InvalidArgument("graspd_tls.cert_file", "is required with graspd_tls.key_file")
               : InvalidArgument("graspd_tls.key_file", "is required with graspd_tls.cert_file");
  }
  return std::nullopt;
}

MaybeError ReadArm(const YAML::Node& node, const std::string& field, ArmCellConfig& arm) {
  if (!node.IsMap()) return InvalidArgument(field, "must be a map");
  MaybeError e;
  auto read = [&](auto&&... args) {
    if (!e) e = Read(node, args...);
  };
  read("name", field + ".name", arm.name);
  read("model", field + ".model", arm.model);
  read("auto_enable", field + ".auto_enable", arm.auto_enable);
  if (!e) e = ReadPose(node["base"], field + ".base", arm.X_WBase);
  if (const YAML::Node c = node["controller"]; c && !e) {
    e = Read(c, "host", field + ".controller.host", arm.controller_host);
    if (!e) e = Read(c, "rtde_port", field + ".controller.rtde_port", arm.rtde_port);
    if (!e) e = Read(c, "dashboard_port", field + ".controller.dashboard_port", arm.dashboard_port);
    if (!e) e = Read(c, "script_port", field + ".controller.script_port", arm.script_port);
  }
  if (const YAML::Node x = node["external_control"]; x && !e) {
    const std::string f = field + ".external_control";
    e = Read(x, "listen_host", f + ".listen_host", arm.listen_host);
    if (!e)
      e = Read(x, "robot_reachable_host", f + ".robot_reachable_host", arm.robot_reachable_host);
    if (!e) e = Read(x, "reverse_port", f + ".reverse_port", arm.reverse_port);
    if (!e) e = Read(x, "trajectory_port", f + ".trajectory_port", arm.trajectory_port);
    if (!e) e = Read(x, "script_command_port", f + ".script_command_port", arm.script_command_port);
    if (!e) e = Read(x, "watchdog_ms", f + ".watchdog_ms", arm.watchdog_ms);
  }
  if (const YAML::Node g = node["gripper"]; g && !e) {
    e = Read(g, "type", field + ".gripper.type", arm.gripper_type);
    if (!e) e = Read(g, "host", field + ".gripper.host", arm.gripper_host);
    if (!e) e = Read(g, "port", field + ".gripper.port", arm.gripper_port);
    if (!e) e = Read(g, "tcp_offset_m", field + ".gripper.tcp_offset_m", arm.tcp_offset_m);
    if (!e) e = ReadNumbers<2>(g["body_size_m"], field + ".gripper.body_size_m", arm.body_size_m);
    if (!e) {
      e = ReadNumbers<3>(g["finger_size_m"], field + ".gripper.finger_size_m", arm.finger_size_m);
    }
  }
  if (const YAML::Node l = node["joint_limits"]; l && !e) {
    e = ReadJoints(l["min_rad"], field + ".joint_limits.min_rad", arm.min_q_rad);
    if (!e) e = ReadJoints(l["max_rad"], field + ".joint_limits.max_rad", arm.max_q_rad);
  }
  if (const YAML::Node w = node["workspace"]; w && !e) {
    e = ReadVector3(w["min"], field + ".workspace.min", arm.workspace_W.min_m);
    if (!e) e = ReadVector3(w["max"], field + ".workspace.max", arm.workspace_W.max_m);
  }
  if (const YAML::Node c = node["caps"]; c && !e) {
    e = Read(c, "max_joint_speed_rad_s", field + ".caps.max_joint_speed_rad_s",
             arm.max_joint_speed_rad_s);
    if (!e) {
      e = Read(c, "max_joint_accel_rad_s2", field + ".caps.max_joint_accel_rad_s2",
               arm.max_joint_accel_rad_s2);
    }
    if (!e) {
      e = Read(c, "max_tool_speed_m_s", field + ".caps.max_tool_speed_m_s", arm.max_tool_speed_m_s);
    }
  }
  if (const YAML::Node q = node["home_q"]; q && !e) {
    if (!q.IsSequence() || q.size() != 6)
      return InvalidArgument(field + ".home_q", "needs 6 joints");
    try {
      for (int i = 0; i < 6; ++i) arm.home_q[i] = q[i].as<double>();
    } catch (const YAML::Exception&) {
      return InvalidArgument(field + ".home_q", "needs 6 numbers");
    }
  }
  return e;
}

}  // namespace

MaybeError ValidateCellConfig(const CellConfig& c) {
  if (c.robot_name.empty()) return InvalidArgument("robot_name", "is required");
  if (c.arms.empty()) return InvalidArgument("arms", "a cell needs at least one arm");
  if (!(c.max_heartbeat_timeout_ms > 0 &&
        c.max_heartbeat_timeout_ms <= kHeartbeatTimeoutCeilingMs)) {
    return InvalidArgument("max_heartbeat_timeout_ms",
                           "must be in (0, " + std::to_string(kHeartbeatTimeoutCeilingMs) + "] ms");
  }
  if (c.heartbeat_period_ms <= 0 || 2 * c.heartbeat_period_ms > c.max_heartbeat_timeout_ms) {
    return InvalidArgument("heartbeat_period_ms",
                           "must be in (0, max_heartbeat_timeout_ms / 2] = (0, " +
                               std::to_string(c.max_heartbeat_timeout_ms / 2) + "] ms");
  }
  if (!(c.max_watchdog_ms > kKeepalivePeriodMs && c.max_watchdog_ms <= kWatchdogCeilingMs)) {
    return InvalidArgument("max_watchdog_ms", "must be in (" + std::to_string(kKeepalivePeriodMs) +
                                                  ", " + std::to_string(kWatchdogCeilingMs) +
                                                  "] ms");
  }
  if (c.reconnect_backoff_ms < 0 || c.reconnect_backoff_ms > 60'000) {
    return InvalidArgument("reconnect_backoff_ms", "must be in [0, 60000] ms");
  }
  if (c.state_period_ms <= 0 || c.state_period_ms > 60'000) {
    return InvalidArgument("state_period_ms", "must be in (0, 60000] ms");
  }
  if (!(c.default_speed_scale > 0.0 && c.default_speed_scale <= 1.0)) {
    return InvalidArgument("default_speed_scale", "must be in (0, 1]");
  }
  if (!(c.lift_m >= 0.0 && c.lift_m <= 0.5))
    return InvalidArgument("lift_m", "must be in [0, 0.5]");
  if (!(c.pregrasp_m > 0.0 && c.pregrasp_m <= 0.3)) {
    return InvalidArgument("pregrasp_m", "must be in (0, 0.3]");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < c.arms.size(); ++i) {
    const ArmCellConfig& a = c.arms[i];
    const std::string f = "arms[" + std::to_string(i) + "]";
    if (a.name.empty()) return InvalidArgument(f + ".name", "is required");
    if (!names.insert(a.name).second) return InvalidArgument(f + ".name", "is used twice");
    if (a.model != "ur5" && a.model != "ur5e") {
      return InvalidArgument(f + ".model", "'" + a.model + "' is not ur5 or ur5e");
    }
    if (a.watchdog_ms <= kKeepalivePeriodMs || a.watchdog_ms > c.max_watchdog_ms) {
      return InvalidArgument(f + ".external_control.watchdog_ms",
                             "must be in (" + std::to_string(kKeepalivePeriodMs) + ", " +
                                 std::to_string(c.max_watchdog_ms) +
                                 "] ms: above the bridge's keepalive period and at most the "
                                 "cell's max_watchdog_ms (0 would let the robot wait forever)");
    }
    if (!a.body_size_m.allFinite() || (a.body_size_m.array() < 0).any() ||
        (a.body_size_m.array() > 1.0).any()) {
      return InvalidArgument(f + ".gripper.body_size_m", "sizes must be in [0, 1] m");
    }
    if (!a.finger_size_m.allFinite() || (a.finger_size_m.array() < 0).any() ||
        (a.finger_size_m.array() > 0.5).any()) {
      return InvalidArgument(f + ".gripper.finger_size_m", "sizes must be in [0, 0.5] m");
    }
    const UrJointLimits ur5;
    for (int j = 0; j < 6; ++j) {
      const std::string index = "[" + std::to_string(j) + "]";
      if (!(a.min_q_rad[j] >= ur5.min_q[j] && a.min_q_rad[j] < a.max_q_rad[j] &&
            a.max_q_rad[j] <= ur5.max_q[j])) {
        return InvalidArgument(f + ".joint_limits.min_rad" + index,
                               "min must be below max, both within the arm's own [" +
                                   std::to_string(ur5.min_q[j]) + ", " +
                                   std::to_string(ur5.max_q[j]) + "] rad");
      }
    }
    if (!(a.tcp_offset_m >= 0.0 && a.tcp_offset_m < 0.5)) {
      return InvalidArgument(f + ".gripper.tcp_offset_m", "must be in [0, 0.5) m");
    }
    if (!(a.max_joint_speed_rad_s > 0.0 && a.max_joint_speed_rad_s <= 3.14)) {
      return InvalidArgument(f + ".caps.max_joint_speed_rad_s", "must be in (0, 3.14] rad/s");
    }
    if (!(a.max_joint_accel_rad_s2 > 0.0 && a.max_joint_accel_rad_s2 <= 40.0)) {
      return InvalidArgument(f + ".caps.max_joint_accel_rad_s2", "must be in (0, 40] rad/s²");
    }
    if (!(a.max_tool_speed_m_s > 0.0 && a.max_tool_speed_m_s <= 3.0)) {
      return InvalidArgument(f + ".caps.max_tool_speed_m_s", "must be in (0, 3] m/s");
    }
    if ((a.workspace_W.min_m.array() >= a.workspace_W.max_m.array()).any()) {
      return InvalidArgument(f + ".workspace", "min must be below max on every axis");
    }
  }
  return std::nullopt;
}

namespace {

Result<CellConfig> ParseCellRoot(const YAML::Node& root) {
  if (!root.IsMap()) return InvalidArgument("cell", "must be a YAML map");
  CellConfig c;
  MaybeError e;
  auto read = [&](const char* key, auto& out) {
    if (!e) e = Read(root, key, key, out);
  };
  read("robot_name", c.robot_name);
  read("frame_id", c.frame_id);
  read("graspd_address", c.graspd_address);
  read("graspd_token_file", c.graspd_token_file);
  if (MaybeError err = ReadGraspdTls(root["graspd_tls"], c.graspd_tls)) return *err;
  read("table_height_m", c.table_height_m);
  read("table_clearance_m", c.table_clearance_m);
  read("heartbeat_period_ms", c.heartbeat_period_ms);
  read("max_heartbeat_timeout_ms", c.max_heartbeat_timeout_ms);
  read("max_watchdog_ms", c.max_watchdog_ms);
  read("reconnect_backoff_ms", c.reconnect_backoff_ms);
  read("state_period_ms", c.state_period_ms);
  read("default_speed_scale", c.default_speed_scale);
  read("lift_m", c.lift_m);
  read("pregrasp_m", c.pregrasp_m);
  if (e) return *e;
  if (const YAML::Node arms = root["arms"]) {
    if (!arms.IsSequence()) return InvalidArgument("arms", "must be a list");
    for (std::size_t i = 0; i < arms.size(); ++i) {
      ArmCellConfig& arm = c.arms.emplace_back();
      if (MaybeError err = ReadArm(arms[i], "arms[" + std::to_string(i) + "]", arm)) return *err;
    }
  }
  if (MaybeError err = ValidateCellConfig(c)) return *err;
  return c;
}

}  // namespace

Result<CellConfig> ParseCellConfig(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return InvalidArgument("cell", std::string("not valid YAML: ") + e.what());
  }
  // A section written as a scalar ("gripper: rg6") makes yaml-cpp's operator[]
  // throw: malformed input, not a crash (found by fuzz/cell_config_fuzzer.cc).
  try {
    return ParseCellRoot(root);
  } catch (const YAML::Exception& e) {
    return InvalidArgument("cell", std::string("malformed: ") + e.what());
  }
}

int EffectiveHeartbeatTimeoutMs(const CellConfig& cell, std::uint64_t announced_ms, bool* clamped) {
  const std::uint64_t most = static_cast<std::uint64_t>(cell.max_heartbeat_timeout_ms);
  const std::uint64_t least = 2 * static_cast<std::uint64_t>(cell.heartbeat_period_ms);
  if (clamped != nullptr) *clamped = announced_ms > most;
  const std::uint64_t wanted = announced_ms == 0 ? most : announced_ms;
  return static_cast<int>(std::max(least, std::min(wanted, most)));
}

Result<CellConfig> LoadCellConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::kNotFound, "cell", "cannot open '" + path + "'"};
  std::stringstream text;
  text << in.rdbuf();
  return ParseCellConfig(text.str());
}

}  // namespace graspd::bridge
