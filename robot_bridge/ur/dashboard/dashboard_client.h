#pragma once
// Universal Robots Dashboard server client (port 29999): newline-terminated
// text commands, one reply line each. Connect reads and checks the greeting
// ("Connected: Universal Robots Dashboard Server"). The typed commands check
// the controller's real reply text ("Powering on", "Brake releasing",
// "Robotmode: RUNNING" ...) and fail with kFailedPrecondition quoting the
// reply when it is anything else; socket errors pass through (see
// tcp_socket.h). Thread safety: every method may be called from any thread;
// commands are serialised (one request / reply at a time).

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "core/common/result.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

inline constexpr char kDashboardGreeting[] = "Connected: Universal Robots Dashboard Server";

class DashboardClient {
 public:
  // `timeout` bounds the connect, the greeting and each typed command.
  static Result<std::unique_ptr<DashboardClient>> Connect(const std::string& host,
                                                          std::uint16_t port,
                                                          std::chrono::milliseconds timeout);

  // Sends `line` (without its newline) and returns the reply line.
  Result<std::string> Command(const std::string& line, std::chrono::milliseconds timeout);

  MaybeError PowerOn();
  MaybeError PowerOff();
  MaybeError BrakeRelease();
  MaybeError Play();
  MaybeError Stop();
  MaybeError UnlockProtectiveStop();
  MaybeError CloseSafetyPopup();
  Result<RobotMode> GetRobotMode();    // "robotmode" → "Robotmode: <NAME>"
  Result<SafetyMode> GetSafetyMode();  // "safetystatus" → "Safetystatus: <NAME>"

  // Wakes a blocked command from another thread.
  void Shutdown() { stream_.Shutdown(); }

 private:
  DashboardClient(net::TcpStream stream, std::chrono::milliseconds timeout)
      : stream_(std::move(stream)), timeout_(timeout) {}
  MaybeError Expect(const std::string& command, const std::string& reply_prefix);
  Result<std::string> ValueAfter(const std::string& command, const std::string& reply_prefix);

  std::mutex mu_;
  net::TcpStream stream_;
  std::chrono::milliseconds timeout_;
};

// Dashboard names back to modes; std::nullopt for an unknown name.
std::optional<RobotMode> ParseRobotMode(const std::string& name);
std::optional<SafetyMode> ParseSafetyMode(const std::string& name);

}  // namespace graspd::ur
