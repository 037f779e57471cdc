#pragma once
// Wire formats of the UR external-control pattern, shared by the bridge
// (external_control.h) and the simulated robot program
// (robot_bridge/sim/controller/external_control_program.h). Every field is a big-endian
// int32; floating-point values travel multiplied by kMultJointState (1e6).
//   reverse socket, bridge → robot, 8 fields:
//     [0] read timeout for the robot's next read, ms (> 0; 0 would block forever)
//     [1..6] joint targets, or for MODE_FORWARD: [1] trajectory action,
//            [2] number of points (TRAJECTORY_START), [3] 0 = joint points
//     [7] control mode
//   trajectory socket, bridge → robot, 21 fields per point:
//     [0..5] q (rad), [6..11] qd (rad/s), [12..17] qdd (rad/s²), [18] point type,
//     [19] segment duration (s, from the previous point or from the start),
//     [20] blend radius (JOINT) or spline type (JOINT_SPLINE: 1 cubic)
//   trajectory socket, robot → bridge: one field, the TrajectoryResult.
//   script-command socket, bridge → robot, 28 fields: [0] command, then its data.
// Pure functions, thread-safe.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd::ur {

inline constexpr double kMultJointState = 1000000.0;
inline constexpr std::size_t kReverseMessageFields = 8;
inline constexpr std::size_t kTrajectoryPointFields = 21;
inline constexpr std::size_t kScriptCommandFields = 28;
inline constexpr std::size_t kReverseMessageBytes = kReverseMessageFields * 4;
inline constexpr std::size_t kTrajectoryPointBytes = kTrajectoryPointFields * 4;
inline constexpr std::size_t kScriptCommandBytes = kScriptCommandFields * 4;
// More points than this in one trajectory are refused (a bounded read on the robot).
inline constexpr std::int32_t kMaxTrajectoryPoints = 100000;

enum class ControlMode : std::int32_t {
  kStopped = -2,
  kUninitialized = -1,
  kIdle = 0,
  kServoj = 1,
  kSpeedj = 2,
  kForward = 3,
};

enum class TrajectoryAction : std::int32_t { kCancel = -1, kNoop = 0, kStart = 1 };
enum class TrajectoryResult : std::int32_t { kSuccess = 0, kCanceled = 1, kFailure = 2 };
enum class TrajectoryPointType : std::int32_t { kJoint = 0, kCartesian = 1, kJointSpline = 2 };
enum class ScriptCommand : std::int32_t { kZeroFtSensor = 0, kSetPayload = 1, kSetToolVoltage = 2 };

const char* TrajectoryResultName(TrajectoryResult result);
const char* ControlModeName(ControlMode mode);

struct ReverseMessage {
  std::int32_t read_timeout_ms = 0;
  std::array<std::int32_t, 6> fields{};
  ControlMode mode = ControlMode::kIdle;
};
ReverseMessage MakeModeMessage(ControlMode mode, std::int32_t read_timeout_ms);
ReverseMessage MakeTrajectoryControl(TrajectoryAction action, std::int32_t point_count,
                                     std::int32_t read_timeout_ms);
TrajectoryAction TrajectoryActionOf(const ReverseMessage& message);  // MODE_FORWARD only
std::int32_t TrajectoryPointCountOf(const ReverseMessage& message);

std::array<std::uint8_t, kReverseMessageBytes> EncodeReverseMessage(const ReverseMessage& message);
ReverseMessage DecodeReverseMessage(std::span<const std::uint8_t, kReverseMessageBytes> bytes);

// All points of `trajectory`, kTrajectoryPointBytes each. Velocities all zero →
// JOINT points (linear), otherwise JOINT_SPLINE (cubic). kInvalidArgument
// ("trajectory", "points[i].q" ...) for an empty trajectory, too many points,
// values that are not finite or do not fit, or a point without a positive
// duration (the first too: the program would run it as a bare movej at the
// controller's default speed).
Result<std::vector<std::uint8_t>> EncodeTrajectory(const JointTrajectory& trajectory);
// One point; `time_from_start_s` accumulates segment durations across calls.
// kInvalidArgument for an unknown point type or a negative duration.
Result<JointTrajectoryPoint> DecodeTrajectoryPoint(
    std::span<const std::uint8_t, kTrajectoryPointBytes> bytes, double* time_from_start_s);

std::array<std::uint8_t, kScriptCommandBytes> EncodeScriptCommand(ScriptCommand command,
                                                                  std::span<const double> values);
struct DecodedScriptCommand {
  std::int32_t command = 0;
  std::array<double, kScriptCommandFields - 1> values{};  // already divided by kMultJointState
};
DecodedScriptCommand DecodeScriptCommand(std::span<const std::uint8_t, kScriptCommandBytes> bytes);

// Big-endian int32 helpers.
void PutInt32(std::int32_t value, std::uint8_t* out);
std::int32_t GetInt32(const std::uint8_t* in);

}  // namespace graspd::ur
