#include "robot_bridge/ur/dashboard/dashboard_client.h"

#include <optional>

namespace graspd::ur {

Result<std::unique_ptr<DashboardClient>> DashboardClient::Connect(
    const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout) {
  auto stream = net::TcpStream::Connect(host, port, timeout);
  if (!stream.ok()) return stream.error();
  auto greeting = stream->ReadLine(timeout);
  if (!greeting.ok()) return greeting.error();
  if (greeting->rfind(kDashboardGreeting, 0) != 0) {
    return Error{ErrorCode::kFailedPrecondition, "",
                 "not a Dashboard server: greeting '" + *greeting + "'"};
  }
  return std::unique_ptr<DashboardClient>(new DashboardClient(std::move(*stream), timeout));
}

Result<std::string> DashboardClient::Command(const std::string& line,
                                             std::chrono::milliseconds timeout) {
  if (line.find('\n') != std::string::npos) {
    return InvalidArgument("line", "a Dashboard command is one line");
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (MaybeError error = stream_.WriteAll(line + "\n")) return *error;
  return stream_.ReadLine(timeout);
}

MaybeError DashboardClient::Expect(const std::string& command, const std::string& reply_prefix) {
  auto reply = Command(command, timeout_);
  if (!reply.ok()) return reply.error();
  if (reply->rfind(reply_prefix, 0) != 0) {
    return Error{ErrorCode::kFailedPrecondition, "",
                 "dashboard '" + command + "' failed: " + *reply};
  }
  return std::nullopt;
}

Result<std::string> DashboardClient::ValueAfter(const std::string& command,
                                                const std::string& reply_prefix) {
  auto reply = Command(command, timeout_);
  if (!reply.ok()) return reply.error();
  if (reply->rfind(reply_prefix, 0) != 0) {
    return Error{ErrorCode::kFailedPrecondition, "",
                 "dashboard '" + command + "' unexpected reply: " + *reply};
  }
  return reply->substr(reply_prefix.size());
}

MaybeError DashboardClient::PowerOn() { return Expect("power on", "Powering on"); }
MaybeError DashboardClient::PowerOff() { return Expect("power off", "Powering off"); }
MaybeError DashboardClient::BrakeRelease() { return Expect("brake release", "Brake releasing"); }
MaybeError DashboardClient::Play() { return Expect("play", "Starting program"); }
MaybeError DashboardClient::Stop() { return Expect("stop", "Stopped"); }
MaybeError DashboardClient::UnlockProtectiveStop() {
  return Expect("unlock protective stop", "Protective stop releasing");
}
MaybeError DashboardClient::CloseSafetyPopup() {
  return Expect("close safety popup", "closing safety popup");
}

Result<RobotMode> DashboardClient::GetRobotMode() {
  auto name = ValueAfter("robotmode", "Robotmode: ");
  if (!name.ok()) return name.error();
  auto mode = ParseRobotMode(*name);
  if (!mode) return Error{ErrorCode::kInternal, "", "unknown robot mode '" + *name + "'"};
  return *mode;
}

Result<SafetyMode> DashboardClient::GetSafetyMode() {
  auto name = ValueAfter("safetystatus", "Safetystatus: ");
  if (!name.ok()) return name.error();
  auto mode = ParseSafetyMode(*name);
  if (!mode) return Error{ErrorCode::kInternal, "", "unknown safety status '" + *name + "'"};
  return *mode;
}

std::optional<RobotMode> ParseRobotMode(const std::string& name) {
  for (int i = static_cast<int>(RobotMode::kNoController);
       i <= static_cast<int>(RobotMode::kUpdatingFirmware); ++i) {
    if (name == RobotModeName(static_cast<RobotMode>(i))) return static_cast<RobotMode>(i);
  }
  return std::nullopt;
}

std::optional<SafetyMode> ParseSafetyMode(const std::string& name) {
  for (int i = static_cast<int>(SafetyMode::kNormal);
       i <= static_cast<int>(SafetyMode::kAutomaticModeSafeguardStop); ++i) {
    if (name == SafetyModeName(static_cast<SafetyMode>(i))) return static_cast<SafetyMode>(i);
  }
  return std::nullopt;
}

}  // namespace graspd::ur
