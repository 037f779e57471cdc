#pragma once
// The simulated controller's Dashboard server (port 29999 on a real UR): the
// greeting "Connected: Universal Robots Dashboard Server", then one reply
// line per newline-terminated command, with the controller's own words:
//   power on / power off / brake release   "Powering on" / "Powering off" / "Brake releasing"
//   play / stop / pause                    "Starting program" / "Stopped" / "Pausing program"
//                                          ("Failed to execute: <cmd>" when not allowed)
//   robotmode / safetystatus / safetymode  "Robotmode: RUNNING", "Safetystatus: NORMAL" ...
//   unlock protective stop                 "Protective stop releasing"
//   close safety popup / close popup       "closing safety popup" / "closing popup"
//   load <p.urp> / get loaded program / programState / running / PolyscopeVersion /
//   get robot model / is in remote control / isProgramSaved / quit / shutdown
//   anything else                          "could not understand: '<cmd>'"
// Commands are matched case-insensitively, as the controller does. Power,
// brakes and protective stops drive the shared SimulatedUrArm; "stop" also
// stops its motion and the external-control program (StopProgram). The loaded program
// starts as the external-control program a UR cell keeps loaded.
// Lifetime and threads as RtdeServer: one thread per client, the destructor
// closes and joins them all; the arm must outlive the server.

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

namespace graspd::ur {

class DashboardServer {
 public:
  static Result<std::unique_ptr<DashboardServer>> Start(SimulatedUrArm& arm,
                                                        const std::string& host,
                                                        std::uint16_t port);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  std::uint16_t port() const { return port_; }
  void DropConnections();  // closes every client connection; keeps accepting

  // The reply the controller gives to one command line (no newline); sets
  // *close when the connection ends after it ("quit").
  std::string Reply(const std::string& line, bool* close);

 private:
  struct Session;
  enum class ProgramState { kStopped, kPlaying, kPaused };
  explicit DashboardServer(SimulatedUrArm& arm);
  void AcceptLoop();
  void Serve(Session& session);

  SimulatedUrArm& arm_;
  net::TcpListener listener_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread accept_thread_;
  std::mutex sessions_mu_;
  std::list<std::unique_ptr<Session>> sessions_;

  std::mutex program_mu_;  // the Dashboard's own program state
  std::string loaded_program_ = "/programs/external_control.urp";
  ProgramState program_state_ = ProgramState::kStopped;
};

}  // namespace graspd::ur
