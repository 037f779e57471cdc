#include "robot_bridge/ur/primary/primary_protocol.h"

#include <bit>
#include <cstring>

namespace graspd::ur {
namespace {

// Sizes EncodeRobotState writes, kept as documentation (clang: unused).
// Robot mode data: e-series (5.x), with the reserved byte.
[[maybe_unused]] constexpr std::size_t kRobotModeDataBytes = 47;
constexpr std::size_t kRobotModeDataMinBytes = 46;
constexpr std::size_t kJointBytes = 41;  // 3 doubles, 4 floats, 1 uint8
constexpr std::size_t kJointDataBytes = kPrimaryHeaderBytes + 6 * kJointBytes;
[[maybe_unused]] constexpr std::size_t kCartesianInfoBytes = kPrimaryHeaderBytes + 12 * 8;
constexpr std::size_t kCartesianInfoMinBytes = kPrimaryHeaderBytes + 6 * 8;
constexpr std::uint8_t kJointModeRunning = 253;
constexpr std::uint8_t kJointModeIdle = 255;
constexpr std::uint8_t kJointModePowerOff = 239;

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>* out) : out_(out) {}
  void U8(std::uint8_t v) { out_->push_back(v); }
  void U32(std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out_->push_back(static_cast<std::uint8_t>(v >> s));
  }
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void U64(std::uint64_t v) {
    for (int s = 56; s >= 0; s -= 8) out_->push_back(static_cast<std::uint8_t>(v >> s));
  }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  void F32(float v) { U32(std::bit_cast<std::uint32_t>(v)); }
  void Bytes(const std::string& s) { out_->insert(out_->end(), s.begin(), s.end()); }
  // Starts a length-prefixed block; Close writes its length.
  std::size_t Open(std::uint8_t type) {
    const std::size_t at = out_->size();
    U32(0);
    U8(type);
    return at;
  }
  void Close(std::size_t at) {
    const auto length = static_cast<std::uint32_t>(out_->size() - at);
    for (int i = 0; i < 4; ++i) (*out_)[at + i] = static_cast<std::uint8_t>(length >> (24 - 8 * i));
  }

 private:
  std::vector<std::uint8_t>* out_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::size_t left() const { return in_.size() - at_; }
  std::uint8_t U8() { return in_[at_++]; }
  std::uint32_t U32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | in_[at_++];
    return v;
  }
  std::uint64_t U64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | in_[at_++];
    return v;
  }
  double F64() { return std::bit_cast<double>(U64()); }
  float F32() { return std::bit_cast<float>(U32()); }
  std::string Text(std::size_t n) {
    std::string s(reinterpret_cast<const char*>(in_.data() + at_), n);
    at_ += n;
    return s;
  }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
};

std::uint32_t LengthAt(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

}  // namespace

std::string PrimaryVersion::ToString() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) + "." +
         std::to_string(build);
}

std::vector<std::uint8_t> EncodeVersionMessage(const PrimaryVersion& version,
                                               std::uint64_t timestamp_us) {
  std::vector<std::uint8_t> out;
  Writer w(&out);
  const std::size_t at = w.Open(kPrimaryRobotMessage);
  w.U64(timestamp_us);
  w.U8(static_cast<std::uint8_t>(-2));  // source: the controller
  w.U8(kRobotMessageVersion);
  const std::string name = version.project_name.substr(0, 127);
  w.U8(static_cast<std::uint8_t>(name.size()));
  w.Bytes(name);
  w.U8(version.major);
  w.U8(version.minor);
  w.I32(version.bugfix);
  w.I32(version.build);
  w.Bytes(version.build_date);
  w.Close(at);
  return out;
}

PrimaryRobotState PrimaryStateFromUrState(const UrState& state) {
  PrimaryRobotState p;
  p.timestamp_us = static_cast<std::uint64_t>(state.timestamp_s * 1e6);
  p.power_on = state.robot_mode == RobotMode::kIdle || state.robot_mode == RobotMode::kRunning ||
               state.robot_mode == RobotMode::kPowerOn;
  p.emergency_stopped = state.safety_mode == SafetyMode::kRobotEmergencyStop ||
                        state.safety_mode == SafetyMode::kSystemEmergencyStop;
  p.protective_stopped = state.safety_mode == SafetyMode::kProtectiveStop;
  p.program_running = state.program_running;
  p.robot_mode = state.robot_mode;
  p.speed_scaling = state.speed_scaling;
  p.q_actual = state.actual_q;
  p.q_target = state.target_q;
  p.qd_actual = state.actual_qd;
  p.tcp_pose = state.actual_TCP_pose;
  p.has_mode_data = p.has_joint_data = p.has_cartesian_info = true;
  return p;
}

std::vector<std::uint8_t> EncodeRobotState(const PrimaryRobotState& s) {
  std::vector<std::uint8_t> out;
  Writer w(&out);
  const std::size_t package = w.Open(kPrimaryRobotState);

  const std::size_t mode = w.Open(kSubRobotModeData);
  w.U64(s.timestamp_us);
  for (bool b : {s.real_robot_connected, s.real_robot_enabled, s.power_on, s.emergency_stopped,
                 s.protective_stopped, s.program_running, s.program_paused}) {
    w.U8(b ? 1 : 0);
  }
  w.U8(static_cast<std::uint8_t>(static_cast<std::int32_t>(s.robot_mode)));
  w.U8(s.control_mode);
  w.F64(s.target_speed_fraction);
  w.F64(s.speed_scaling);
  w.F64(s.target_speed_fraction_limit);
  w.U8(0);  // reserved (e-series)
  w.Close(mode);

  const std::size_t joints = w.Open(kSubJointData);
  const std::uint8_t joint_mode = s.robot_mode == RobotMode::kRunning ? kJointModeRunning
                                  : s.power_on                        ? kJointModeIdle
                                                                      : kJointModePowerOff;
  for (std::size_t j = 0; j < 6; ++j) {
    w.F64(s.q_actual[j]);
    w.F64(s.q_target[j]);
    w.F64(s.qd_actual[j]);
    w.F32(0.0f);                       // current, A
    w.F32(s.power_on ? 48.0f : 0.0f);  // voltage, V
    w.F32(32.0f);                      // motor temperature, °C
    w.F32(0.0f);                       // obsolete
    w.U8(joint_mode);
  }
  w.Close(joints);

  const std::size_t cartesian = w.Open(kSubCartesianInfo);
  for (double v : s.tcp_pose) w.F64(v);
  for (int i = 0; i < 6; ++i) w.F64(0.0);  // TCP offset
  w.Close(cartesian);

  w.Close(package);
  return out;
}

Result<PrimaryRobotState> DecodeRobotState(std::span<const std::uint8_t> body) {
  PrimaryRobotState s;
  std::size_t at = 0;
  while (at < body.size()) {
    if (body.size() - at < kPrimaryHeaderBytes) {
      return InvalidArgument("robot_state.sub_package", "truncated sub-package header");
    }
    const std::uint32_t length = LengthAt(body.data() + at);
    if (length < kPrimaryHeaderBytes || length > body.size() - at) {
      return InvalidArgument("robot_state.sub_package.length",
                             "length " + std::to_string(length) + " does not fit the package");
    }
    const std::uint8_t type = body[at + 4];
    Reader r(body.subspan(at + kPrimaryHeaderBytes, length - kPrimaryHeaderBytes));
    if (type == kSubRobotModeData && length >= kRobotModeDataMinBytes) {
      s.timestamp_us = r.U64();
      s.real_robot_connected = r.U8() != 0;
      s.real_robot_enabled = r.U8() != 0;
      s.power_on = r.U8() != 0;
      s.emergency_stopped = r.U8() != 0;
      s.protective_stopped = r.U8() != 0;
      s.program_running = r.U8() != 0;
      s.program_paused = r.U8() != 0;
      s.robot_mode = static_cast<RobotMode>(static_cast<std::int8_t>(r.U8()));
      s.control_mode = r.U8();
      s.target_speed_fraction = r.F64();
      s.speed_scaling = r.F64();
      s.target_speed_fraction_limit = r.F64();
      s.has_mode_data = true;
    } else if (type == kSubJointData && length >= kJointDataBytes) {
      for (std::size_t j = 0; j < 6; ++j) {
        s.q_actual[j] = r.F64();
        s.q_target[j] = r.F64();
        s.qd_actual[j] = r.F64();
        for (int k = 0; k < 4; ++k) r.F32();
        r.U8();
      }
      s.has_joint_data = true;
    } else if (type == kSubCartesianInfo && length >= kCartesianInfoMinBytes) {
      for (double& v : s.tcp_pose) v = r.F64();
      s.has_cartesian_info = true;
    } else if (type <= kSubCartesianInfo && type != 2 && type != 3) {
      return InvalidArgument("robot_state.sub_package.length",
                             "sub-package " + std::to_string(type) + " too short (" +
                                 std::to_string(length) + " bytes)");
    }
    at += length;
  }
  return s;
}

Result<std::optional<PrimaryVersion>> DecodeVersionMessage(std::span<const std::uint8_t> body) {
  if (body.size() < 10) return InvalidArgument("robot_message", "shorter than its header");
  Reader r(body);
  r.U64();  // timestamp
  r.U8();   // source
  if (r.U8() != kRobotMessageVersion) return std::optional<PrimaryVersion>();
  // The header check above covers timestamp, source and type, not the name's length byte
  // (a 10-byte version message read past its end: found by fuzz/primary_fuzzer).
  if (r.left() < 1) return InvalidArgument("version_message.project_name", "missing");
  PrimaryVersion v;
  const std::size_t name_length = r.U8();
  if (r.left() < name_length + 10) {
    return InvalidArgument("version_message.project_name", "longer than the message");
  }
  v.project_name = r.Text(name_length);
  v.major = r.U8();
  v.minor = r.U8();
  v.bugfix = static_cast<std::int32_t>(r.U32());
  v.build = static_cast<std::int32_t>(r.U32());
  v.build_date = r.Text(r.left());
  return std::optional<PrimaryVersion>(v);
}

void PrimaryStreamParser::Append(std::span<const std::uint8_t> bytes) {
  if (offset_ > 0 && offset_ == buffer_.size()) {
    buffer_.clear();
    offset_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

Result<std::optional<PrimaryPackage>> PrimaryStreamParser::Next() {
  const std::size_t available = buffer_.size() - offset_;
  if (available < 4) return std::optional<PrimaryPackage>();
  const std::uint32_t length = LengthAt(buffer_.data() + offset_);
  if (length < kPrimaryHeaderBytes || length > kMaxPrimaryPackageBytes) {
    return InvalidArgument("package.length", "length " + std::to_string(length) + " outside [5, " +
                                                 std::to_string(kMaxPrimaryPackageBytes) + "]");
  }
  if (available < length) return std::optional<PrimaryPackage>();
  PrimaryPackage package;
  package.type = buffer_[offset_ + 4];
  package.body.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(offset_ + kPrimaryHeaderBytes),
                      buffer_.begin() + static_cast<std::ptrdiff_t>(offset_ + length));
  offset_ += length;
  if (offset_ > 65536) {  // keep the buffer small on long streams
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
  }
  return std::optional<PrimaryPackage>(std::move(package));
}

}  // namespace graspd::ur
