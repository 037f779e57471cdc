#pragma once
// The simulated controller's RTDE server (port 30004 on a real UR): protocol
// version 2, controller version 5.11.1.108318, output recipes over any of the
// variables in rtde_data.h (unknown names answer NOT_FOUND and the recipe is
// refused with id 0), input recipes (values accepted and kept), start /
// pause. While started, a session sends one data package per period on a
// steady timer (sleep until each tick, 1..500 Hz). A tick up to 100 ms late
// is still sent, so after a scheduling stall of the (not real-time) simulator
// process the stream catches up on its grid with the backlog back to back (at
// most 50 packages at 500 Hz); after a longer stall the missed ticks are
// skipped (the real controller drops packages) rather than sent as one
// burst. Values come from the shared SimulatedUrArm; `timestamp` is the tick's time on the
// controller's clock (seconds since the server started), so consecutive packages differ by exactly
// one period and a gap means a lost package. Lifetime: the arm must outlive the server; the
// destructor stops accepting, closes every session and joins its threads. Thread safety: all
// methods may be called from any thread. Each client gets its own reader and sender threads.

#include <atomic>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/common/result.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/sim/arm/simulated_ur_arm.h"
#include "robot_bridge/ur/rtde/rtde_protocol.h"

namespace graspd::ur {

inline constexpr rtde::ControllerVersion kSimulatedControllerVersion{5, 11, 1, 108318};

class RtdeServer {
 public:
  // Binds host:port (0 = an ephemeral port, see port()) and starts accepting.
  static Result<std::unique_ptr<RtdeServer>> Start(SimulatedUrArm& arm, const std::string& host,
                                                   std::uint16_t port);
  ~RtdeServer();
  RtdeServer(const RtdeServer&) = delete;
  RtdeServer& operator=(const RtdeServer&) = delete;

  std::uint16_t port() const { return port_; }
  // Closes every client connection now (fault injection: a dropped link);
  // the server keeps accepting new ones.
  void DropConnections();
  // Sessions currently open.
  std::size_t connections();
  // Fault injection: while paused, started sessions send no data packages but
  // stay connected (a controller whose state stream went silent).
  void PauseSending(bool paused);

 private:
  struct Session;
  explicit RtdeServer(SimulatedUrArm& arm);
  void AcceptLoop();
  void ReapFinishedLocked();
  void Read(Session& session);
  void Send(Session& session);
  MaybeError Handle(Session& session, const rtde::Package& package);

  SimulatedUrArm& arm_;
  net::TcpListener listener_;
  std::uint16_t port_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::atomic<bool> stopping_{false};
  std::atomic<bool> paused_{false};
  std::thread accept_thread_;
  std::mutex sessions_mu_;
  std::list<std::unique_ptr<Session>> sessions_;
};

}  // namespace graspd::ur
