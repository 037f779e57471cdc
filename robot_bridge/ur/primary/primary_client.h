#pragma once
// The bridge's client of the UR primary / secondary interface (30001 / 30002):
// reads the VERSION message the controller sends on connect, parses the
// ROBOT_STATE packages it streams at 10 Hz, and sends URScript (the
// external-control program) as text. Errors: those of net::TcpStream
// ("connection closed", timeouts), kInvalidArgument for a malformed package
// (the stream cannot be resynchronised; reconnect). Thread safety: one thread
// may ReadState while another SendScripts; otherwise not thread-safe.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/ur/primary/primary_protocol.h"

namespace graspd::ur {

class PrimaryClient {
 public:
  // Connects and waits (within timeout) for the VERSION message.
  static Result<std::unique_ptr<PrimaryClient>> Connect(const std::string& host, std::uint16_t port,
                                                        std::chrono::milliseconds timeout);

  // Sends `urscript` (a newline is appended when missing). The controller runs
  // a "def name(): ... end" program as soon as its last line arrives.
  MaybeError SendScript(const std::string& urscript);
  // The next ROBOT_STATE package (other packages are skipped).
  Result<PrimaryRobotState> ReadState(std::chrono::milliseconds timeout);
  const std::string& controller_version() const { return controller_version_; }
  const PrimaryVersion& version() const { return version_; }
  void Close() { stream_.Shutdown(); }

 private:
  explicit PrimaryClient(net::TcpStream stream) : stream_(std::move(stream)) {}
  // The next package of any type within the deadline.
  Result<PrimaryPackage> ReadPackage(std::chrono::steady_clock::time_point deadline);

  net::TcpStream stream_;
  PrimaryStreamParser parser_;
  PrimaryVersion version_;
  std::string controller_version_;
};

}  // namespace graspd::ur
