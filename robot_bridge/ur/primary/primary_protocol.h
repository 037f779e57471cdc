#pragma once
// The UR primary / secondary client interface (ports 30001 / 30002) framing
// and the packages graspd uses, shared by the bridge's PrimaryClient and the
// simulator's server. Big-endian throughout. A package is
//   int32 length (including these 5 bytes), uint8 type, body.
// ROBOT_STATE (16): a body of sub-packages, each int32 length (including its
// 5-byte header), uint8 sub-type, data: ROBOT_MODE_DATA (0), JOINT_DATA (1),
// CARTESIAN_INFO (4), others skipped. ROBOT_MESSAGE (20): uint64 timestamp,
// int8 source, uint8 message type; VERSION (3) follows with int8 name length,
// name, uint8 major, uint8 minor, int32 bugfix, int32 build, build date (rest).
// Errors: kInvalidArgument with `field` naming the bad length or package.
// Pure functions and a single-threaded stream parser.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/motion/joint_trajectory.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

inline constexpr std::uint8_t kPrimaryRobotState = 16;
inline constexpr std::uint8_t kPrimaryRobotMessage = 20;
inline constexpr std::uint8_t kSubRobotModeData = 0;
inline constexpr std::uint8_t kSubJointData = 1;
inline constexpr std::uint8_t kSubCartesianInfo = 4;
inline constexpr std::uint8_t kRobotMessageVersion = 3;
inline constexpr std::size_t kPrimaryHeaderBytes = 5;
// Real packages are a few kB; anything beyond this is a framing error.
inline constexpr std::size_t kMaxPrimaryPackageBytes = 1 << 20;

struct PrimaryVersion {
  std::string project_name = "URControl";
  std::uint8_t major = 5;
  std::uint8_t minor = 12;
  std::int32_t bugfix = 0;
  std::int32_t build = 0;
  std::string build_date;
  std::string ToString() const;  // "5.12.0.0"
};

// ROBOT_MODE_DATA + JOINT_DATA (+ CARTESIAN_INFO) of one ROBOT_STATE package.
struct PrimaryRobotState {
  std::uint64_t timestamp_us = 0;
  bool real_robot_connected = true;
  bool real_robot_enabled = true;
  bool power_on = false;
  bool emergency_stopped = false;
  bool protective_stopped = false;
  bool program_running = false;
  bool program_paused = false;
  RobotMode robot_mode = RobotMode::kPowerOff;
  std::uint8_t control_mode = 0;
  double target_speed_fraction = 1.0;
  double speed_scaling = 1.0;
  double target_speed_fraction_limit = 1.0;
  JointVector q_actual{};            // rad
  JointVector q_target{};            // rad
  JointVector qd_actual{};           // rad/s
  std::array<double, 6> tcp_pose{};  // x, y, z (m), rx, ry, rz (rad), base frame
  bool has_mode_data = false;
  bool has_joint_data = false;
  bool has_cartesian_info = false;
};

struct PrimaryPackage {
  std::uint8_t type = 0;
  std::vector<std::uint8_t> body;  // after the 5-byte header
};

// Whole packages.
std::vector<std::uint8_t> EncodeVersionMessage(const PrimaryVersion& version,
                                               std::uint64_t timestamp_us);
std::vector<std::uint8_t> EncodeRobotState(const PrimaryRobotState& state);
PrimaryRobotState PrimaryStateFromUrState(const UrState& state);

// Bodies (PrimaryPackage::body).
Result<PrimaryRobotState> DecodeRobotState(std::span<const std::uint8_t> body);
// std::nullopt for a robot message that is not VERSION.
Result<std::optional<PrimaryVersion>> DecodeVersionMessage(std::span<const std::uint8_t> body);

// Splits a byte stream into packages, whatever the read boundaries (split or
// merged). After an error (a length < 5 or > kMaxPrimaryPackageBytes) the
// stream cannot be resynchronised: the caller drops the connection.
class PrimaryStreamParser {
 public:
  void Append(std::span<const std::uint8_t> bytes);
  // The next complete package, std::nullopt when more bytes are needed.
  Result<std::optional<PrimaryPackage>> Next();

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t offset_ = 0;
};

}  // namespace graspd::ur
