// The UrState side of rtde_data.h: which output variable carries which field.
#include <cstdint>

#include "robot_bridge/ur/rtde/rtde_data.h"

namespace graspd::ur::rtde {
namespace {

// joint_mode values of the controller's joints.
constexpr std::int32_t kJointPowerOff = 239;
constexpr std::int32_t kJointRunning = 253;
constexpr std::int32_t kJointIdle = 255;

std::uint32_t RobotStatusBits(const UrState& s) {
  const bool powered = s.robot_mode == RobotMode::kIdle || s.robot_mode == RobotMode::kRunning ||
                       s.robot_mode == RobotMode::kPowerOn || s.robot_mode == RobotMode::kBackdrive;
  return (powered ? 1u : 0u) | (s.program_running ? 2u : 0u);
}

std::uint32_t SafetyStatusBits(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::kNormal:
      return 1u << 0;
    case SafetyMode::kReduced:
      return 1u << 1;
    case SafetyMode::kProtectiveStop:
      return (1u << 2) | (1u << 10);
    case SafetyMode::kRecovery:
      return 1u << 3;
    case SafetyMode::kSafeguardStop:
    case SafetyMode::kAutomaticModeSafeguardStop:
      return (1u << 4) | (1u << 10);
    case SafetyMode::kSystemEmergencyStop:
      return (1u << 5) | (1u << 7) | (1u << 10);
    case SafetyMode::kRobotEmergencyStop:
      return (1u << 6) | (1u << 7) | (1u << 10);
    case SafetyMode::kViolation:
      return (1u << 8) | (1u << 10);
    case SafetyMode::kFault:
      return (1u << 9) | (1u << 10);
    default:
      return 0;
  }
}

template <typename T>
MaybeError Take(std::string_view name, const Value& value, T* out) {
  const T* v = std::get_if<T>(&value);
  if (v == nullptr) {
    return InvalidArgument(std::string(name),
                           std::string("unexpected type ") + DataTypeName(TypeOf(value)));
  }
  *out = *v;
  return std::nullopt;
}

}  // namespace

Value OutputValueFromState(std::string_view name, const UrState& s) {
  if (name == "timestamp") return s.timestamp_s;
  if (name == "actual_q") return s.actual_q;
  if (name == "actual_qd") return s.actual_qd;
  if (name == "target_q") return s.target_q;
  if (name == "target_qd") return s.actual_qd;
  if (name == "actual_TCP_pose" || name == "target_TCP_pose") return s.actual_TCP_pose;
  if (name == "robot_mode") return static_cast<std::int32_t>(s.robot_mode);
  if (name == "safety_mode" || name == "safety_status") {
    return static_cast<std::int32_t>(s.safety_mode);
  }
  if (name == "speed_scaling" || name == "speed_scaling_combined") return s.speed_scaling;
  if (name == "target_speed_fraction") return 1.0;
  if (name == "runtime_state") {
    return static_cast<std::uint32_t>(s.program_running ? RuntimeState::kPlaying
                                                        : RuntimeState::kStopped);
  }
  if (name == "robot_status_bits") return RobotStatusBits(s);
  if (name == "safety_status_bits") return SafetyStatusBits(s.safety_mode);
  if (name == "joint_mode") {
    std::int32_t mode = kJointPowerOff;
    if (s.robot_mode == RobotMode::kRunning) mode = kJointRunning;
    if (s.robot_mode == RobotMode::kIdle) mode = kJointIdle;
    std::array<std::int32_t, 6> modes;
    modes.fill(mode);
    return modes;
  }
  const std::optional<DataType> type = OutputVariableType(name);
  return ZeroValue(type.value_or(DataType::kDouble));
}

MaybeError ApplyOutputValue(std::string_view name, const Value& value, UrState* s) {
  if (name == "timestamp") return Take(name, value, &s->timestamp_s);
  if (name == "actual_q") return Take(name, value, &s->actual_q);
  if (name == "actual_qd") return Take(name, value, &s->actual_qd);
  if (name == "target_q") return Take(name, value, &s->target_q);
  if (name == "actual_TCP_pose") return Take(name, value, &s->actual_TCP_pose);
  if (name == "speed_scaling") return Take(name, value, &s->speed_scaling);
  if (name == "robot_mode" || name == "safety_mode") {
    std::int32_t mode = 0;
    if (MaybeError error = Take(name, value, &mode)) return error;
    if (name == "robot_mode") {
      if (mode < static_cast<std::int32_t>(RobotMode::kNoController) ||
          mode > static_cast<std::int32_t>(RobotMode::kUpdatingFirmware)) {
        return InvalidArgument("robot_mode", "unknown robot mode " + std::to_string(mode));
      }
      s->robot_mode = static_cast<RobotMode>(mode);
    } else {
      if (mode < static_cast<std::int32_t>(SafetyMode::kNormal) ||
          mode > static_cast<std::int32_t>(SafetyMode::kAutomaticModeSafeguardStop)) {
        return InvalidArgument("safety_mode", "unknown safety mode " + std::to_string(mode));
      }
      s->safety_mode = static_cast<SafetyMode>(mode);
    }
    return std::nullopt;
  }
  if (name == "runtime_state") {
    std::uint32_t runtime = 0;
    if (MaybeError error = Take(name, value, &runtime)) return error;
    s->program_running = runtime == static_cast<std::uint32_t>(RuntimeState::kPlaying);
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace graspd::ur::rtde
