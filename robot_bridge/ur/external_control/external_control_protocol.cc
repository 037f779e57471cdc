#include "robot_bridge/ur/external_control/external_control_protocol.h"

#include <cmath>
#include <limits>
#include <string>

namespace graspd::ur {
namespace {

// A value times kMultJointState as int32, or std::nullopt when it does not fit.
std::optional<std::int32_t> Scaled(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  const double scaled = std::round(value * kMultJointState);
  if (scaled > std::numeric_limits<std::int32_t>::max() ||
      scaled < std::numeric_limits<std::int32_t>::min()) {
    return std::nullopt;
  }
  return static_cast<std::int32_t>(scaled);
}

double Unscaled(std::int32_t value) { return static_cast<double>(value) / kMultJointState; }

MaybeError PutVector(const JointVector& values, const std::string& field, std::uint8_t* out) {
  for (std::size_t j = 0; j < values.size(); ++j) {
    std::optional<std::int32_t> scaled = Scaled(values[j]);
    if (!scaled) {
      return InvalidArgument(field + "[" + std::to_string(j) + "]",
                             "not finite or too large to encode (|value| < 2147)");
    }
    PutInt32(*scaled, out + 4 * j);
  }
  return std::nullopt;
}

}  // namespace

void PutInt32(std::int32_t value, std::uint8_t* out) {
  const auto u = static_cast<std::uint32_t>(value);
  out[0] = static_cast<std::uint8_t>(u >> 24);
  out[1] = static_cast<std::uint8_t>(u >> 16);
  out[2] = static_cast<std::uint8_t>(u >> 8);
  out[3] = static_cast<std::uint8_t>(u);
}

std::int32_t GetInt32(const std::uint8_t* in) {
  const std::uint32_t u = (std::uint32_t{in[0]} << 24) | (std::uint32_t{in[1]} << 16) |
                          (std::uint32_t{in[2]} << 8) | std::uint32_t{in[3]};
  return static_cast<std::int32_t>(u);
}

const char* TrajectoryResultName(TrajectoryResult result) {
  switch (result) {
    case TrajectoryResult::kSuccess:
      return "SUCCESS";
    case TrajectoryResult::kCanceled:
      return "CANCELED";
    case TrajectoryResult::kFailure:
      return "FAILURE";
  }
  return "UNKNOWN";
}

const char* ControlModeName(ControlMode mode) {
  switch (mode) {
    case ControlMode::kStopped:
      return "MODE_STOPPED";
    case ControlMode::kUninitialized:
      return "MODE_UNINITIALIZED";
    case ControlMode::kIdle:
      return "MODE_IDLE";
    case ControlMode::kServoj:
      return "MODE_SERVOJ";
    case ControlMode::kSpeedj:
      return "MODE_SPEEDJ";
    case ControlMode::kForward:
      return "MODE_FORWARD";
  }
  return "UNKNOWN";
}

ReverseMessage MakeModeMessage(ControlMode mode, std::int32_t read_timeout_ms) {
  ReverseMessage message;
  message.read_timeout_ms = read_timeout_ms;
  message.mode = mode;
  if (mode == ControlMode::kForward) {
    message.fields[0] = static_cast<std::int32_t>(TrajectoryAction::kNoop);
  }
  return message;
}

ReverseMessage MakeTrajectoryControl(TrajectoryAction action, std::int32_t point_count,
                                     std::int32_t read_timeout_ms) {
  ReverseMessage message = MakeModeMessage(ControlMode::kForward, read_timeout_ms);
  message.fields[0] = static_cast<std::int32_t>(action);
  message.fields[1] = action == TrajectoryAction::kStart ? point_count : 0;
  message.fields[2] = 0;  // joint-space points
  return message;
}

TrajectoryAction TrajectoryActionOf(const ReverseMessage& message) {
  switch (message.fields[0]) {
    case static_cast<std::int32_t>(TrajectoryAction::kStart):
      return TrajectoryAction::kStart;
    case static_cast<std::int32_t>(TrajectoryAction::kCancel):
      return TrajectoryAction::kCancel;
    default:
      return TrajectoryAction::kNoop;
  }
}

std::int32_t TrajectoryPointCountOf(const ReverseMessage& message) { return message.fields[1]; }

std::array<std::uint8_t, kReverseMessageBytes> EncodeReverseMessage(const ReverseMessage& message) {
  std::array<std::uint8_t, kReverseMessageBytes> bytes{};
  PutInt32(message.read_timeout_ms, bytes.data());
  for (std::size_t i = 0; i < message.fields.size(); ++i) {
    PutInt32(message.fields[i], bytes.data() + 4 * (i + 1));
  }
  PutInt32(static_cast<std::int32_t>(message.mode), bytes.data() + 28);
  return bytes;
}

ReverseMessage DecodeReverseMessage(std::span<const std::uint8_t, kReverseMessageBytes> bytes) {
  ReverseMessage message;
  message.read_timeout_ms = GetInt32(bytes.data());
  for (std::size_t i = 0; i < message.fields.size(); ++i) {
    message.fields[i] = GetInt32(bytes.data() + 4 * (i + 1));
  }
  message.mode = static_cast<ControlMode>(GetInt32(bytes.data() + 28));
  return message;
}

Result<std::vector<std::uint8_t>> EncodeTrajectory(const JointTrajectory& trajectory) {
  if (trajectory.empty()) return InvalidArgument("trajectory", "no points");
  if (trajectory.size() > static_cast<std::size_t>(kMaxTrajectoryPoints)) {
    return InvalidArgument("trajectory",
                           "more than " + std::to_string(kMaxTrajectoryPoints) + " points");
  }
  std::vector<std::uint8_t> bytes(trajectory.size() * kTrajectoryPointBytes);
  double previous_time_s = 0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const JointTrajectoryPoint& point = trajectory[i];
    const std::string where = "points[" + std::to_string(i) + "]";
    std::uint8_t* out = bytes.data() + i * kTrajectoryPointBytes;
    if (auto e = PutVector(point.q, where + ".q", out)) return *e;
    if (auto e = PutVector(point.qd, where + ".qd", out + 24)) return *e;
    if (auto e = PutVector(JointVector{}, where + ".qdd", out + 48)) return *e;
    const double segment_s = point.time_from_start_s - previous_time_s;
    std::optional<std::int32_t> segment = Scaled(segment_s);
    // Every segment, the first included, needs a duration: the program runs a
    // point without one as a bare movej at the controller's default speed.
    if (!segment || !(segment_s > 0)) {
      return InvalidArgument(where + ".time_from_start_s",
                             "not finite, not after the previous point (the first: after 0), or "
                             "more than 2147 s after it");
    }
    bool has_velocity = false;
    for (double v : point.qd) has_velocity = has_velocity || v != 0;
    const TrajectoryPointType type =
        has_velocity ? TrajectoryPointType::kJointSpline : TrajectoryPointType::kJoint;
    PutInt32(static_cast<std::int32_t>(type), out + 72);
    PutInt32(*segment, out + 76);
    // JOINT: blend radius 0 (stop exactly at each point); JOINT_SPLINE: 1 = cubic.
    PutInt32(has_velocity ? 1 : 0, out + 80);
    previous_time_s = point.time_from_start_s;
  }
  return bytes;
}

Result<JointTrajectoryPoint> DecodeTrajectoryPoint(
    std::span<const std::uint8_t, kTrajectoryPointBytes> bytes, double* time_from_start_s) {
  JointTrajectoryPoint point;
  for (std::size_t j = 0; j < 6; ++j) {
    point.q[j] = Unscaled(GetInt32(bytes.data() + 4 * j));
    point.qd[j] = Unscaled(GetInt32(bytes.data() + 24 + 4 * j));
  }
  const std::int32_t type = GetInt32(bytes.data() + 72);
  if (type != static_cast<std::int32_t>(TrajectoryPointType::kJoint) &&
      type != static_cast<std::int32_t>(TrajectoryPointType::kJointSpline)) {
    return InvalidArgument("point_type",
                           "only joint-space points are supported, got " + std::to_string(type));
  }
  const double segment_s = Unscaled(GetInt32(bytes.data() + 76));
  if (segment_s < 0) return InvalidArgument("segment_time", "negative");
  *time_from_start_s += segment_s;
  point.time_from_start_s = *time_from_start_s;
  return point;
}

std::array<std::uint8_t, kScriptCommandBytes> EncodeScriptCommand(ScriptCommand command,
                                                                  std::span<const double> values) {
  GRASPD_CHECK(values.size() < kScriptCommandFields);
  std::array<std::uint8_t, kScriptCommandBytes> bytes{};
  PutInt32(static_cast<std::int32_t>(command), bytes.data());
  for (std::size_t i = 0; i < values.size(); ++i) {
    PutInt32(Scaled(values[i]).value_or(0), bytes.data() + 4 * (i + 1));
  }
  return bytes;
}

DecodedScriptCommand DecodeScriptCommand(std::span<const std::uint8_t, kScriptCommandBytes> bytes) {
  DecodedScriptCommand decoded;
  decoded.command = GetInt32(bytes.data());
  for (std::size_t i = 0; i < decoded.values.size(); ++i) {
    decoded.values[i] = Unscaled(GetInt32(bytes.data() + 4 * (i + 1)));
  }
  return decoded;
}

}  // namespace graspd::ur
