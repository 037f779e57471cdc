#pragma once
// The simulated controller's primary (30001) or secondary (30002) client
// interface: on connect a VERSION message, then a ROBOT_STATE package
// (ROBOT_MODE_DATA, JOINT_DATA, CARTESIAN_INFO from the shared arm) every
// 100 ms; URScript sent by the client is collected into whole programs
// ("def|sec name(): ... end" up to an unindented "end") or single lines and
// handed to `on_script` (called on the client's thread; it must not block long).
// A client sending more than 1 MiB without completing a program is dropped.
// Threads: one accept thread, one per client; the destructor closes and joins
// them. The arm must outlive the server.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/sim/arm/simulated_ur_arm.h"
#include "robot_bridge/ur/primary/primary_protocol.h"

namespace graspd::ur {

// Splits received URScript text into programs and single-line commands.
class UrScriptCollector {
 public:
  static constexpr std::size_t kMaxPendingBytes = 1 << 20;
  // The scripts completed by `text`; kResourceExhausted past kMaxPendingBytes.
  Result<std::vector<std::string>> Append(std::string_view text);

 private:
  std::string line_;     // the current, unterminated line
  std::string program_;  // the current program's lines so far
  bool in_program_ = false;
};

class PrimaryInterfaceServer {
 public:
  using ScriptHandler = std::function<void(const std::string& script)>;
  static Result<std::unique_ptr<PrimaryInterfaceServer>> Start(
      SimulatedUrArm& arm, const std::string& host, std::uint16_t port, PrimaryVersion version,
      ScriptHandler on_script,
      std::chrono::milliseconds state_period = std::chrono::milliseconds(100));
  ~PrimaryInterfaceServer();
  PrimaryInterfaceServer(const PrimaryInterfaceServer&) = delete;
  PrimaryInterfaceServer& operator=(const PrimaryInterfaceServer&) = delete;

  std::uint16_t port() const { return port_; }
  // Closes every client connection now; keeps accepting.
  void DropConnections();
  std::size_t connections();

 private:
  struct Session {
    std::shared_ptr<net::TcpStream> stream;
    std::thread thread;
    std::atomic<bool> done{false};
  };
  PrimaryInterfaceServer(SimulatedUrArm& arm, PrimaryVersion version, ScriptHandler on_script,
                         std::chrono::milliseconds state_period);
  void AcceptLoop();
  void Serve(Session& session);

  SimulatedUrArm& arm_;
  const PrimaryVersion version_;
  const ScriptHandler on_script_;
  const std::chrono::milliseconds state_period_;
  net::TcpListener listener_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread accept_thread_;
  std::mutex sessions_mu_;
  std::list<std::unique_ptr<Session>> sessions_;
};

}  // namespace graspd::ur
