#pragma once
// The simulated controller "running" graspd's external-control program
// (robot_bridge/ur/external_control/control_script.h), with the same protocol as the URScript:
// it connects back to the reverse, trajectory and script-command host:ports
// named in the program header; reads each reverse message with the read
// timeout (first the header's GRASPD_READ_TIMEOUT_MS, then each message's
// field 0) — a lapse is the watchdog: stopj, the program ends and disconnects;
// MODE_STOPPED (or a non-positive read timeout, which would block forever)
// ends it the same way; TRAJECTORY_START reads the points from the trajectory
// socket and makes the arm follow them; SUCCESS, CANCELED (TRAJECTORY_CANCEL,
// leaving MODE_FORWARD) or FAILURE (protective stop, the arm refusing to move)
// is reported on the trajectory socket; when the program ends mid-trajectory
// nothing is reported (the bridge sees the sockets close). The arm's
// program_running is true while the program runs; power off or the
// Dashboard's stop (SimulatedUrArm::StopProgram) also end it.
// Threads: the control thread, a trajectory monitor and a script-command
// reader; Stop() / the destructor end and join them. The arm must outlive it.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/sim/arm/simulated_ur_arm.h"
#include "robot_bridge/ur/external_control/control_script.h"
#include "robot_bridge/ur/external_control/external_control_protocol.h"

namespace graspd::ur {

class ExternalControlProgram {
 public:
  struct Hooks {
    std::function<void()> on_motion_command;  // each TRAJECTORY_START that moved the arm
    // Every trajectory as decoded from the wire (times from the segment durations), before
    // the arm follows it.
    std::function<void(const JointTrajectory&)> on_trajectory;
  };
  // Starts the program (it connects back on its own thread).
  static std::unique_ptr<ExternalControlProgram> Start(SimulatedUrArm& arm,
                                                       const ControlScriptParams& params,
                                                       Hooks hooks = {});
  ~ExternalControlProgram();
  ExternalControlProgram(const ExternalControlProgram&) = delete;
  ExternalControlProgram& operator=(const ExternalControlProgram&) = delete;

  // Ends the program now (stopj, sockets closed) and waits for it.
  void Stop();
  bool running() const { return running_; }
  // Blocks until the program has ended or timeout passed; true when ended.
  bool WaitUntilEnded(std::chrono::milliseconds timeout);
  // Why it ended ("watchdog lapsed", "MODE_STOPPED", ...); empty while running.
  std::string end_reason();
  const ControlScriptParams& params() const { return params_; }

 private:
  ExternalControlProgram(SimulatedUrArm& arm, const ControlScriptParams& params, Hooks hooks);
  void Run();
  std::string ControlLoop();  // returns the end reason
  void StartTrajectory(std::int32_t point_count);
  void CancelTrajectory();
  void MonitorTrajectory();
  void ReadScriptCommands();
  void SendResult(TrajectoryResult result);

  SimulatedUrArm& arm_;
  const ControlScriptParams params_;
  const Hooks hooks_;
  net::TcpStream reverse_, trajectory_, script_command_;

  std::atomic<bool> running_{true};
  std::atomic<bool> stop_requested_{false};
  std::thread control_thread_;

  std::mutex mu_;  // trajectory state and the trajectory socket's writes
  std::condition_variable ended_cv_;
  bool ended_ = false;
  bool trajectory_active_ = false;
  std::string end_reason_;
};

}  // namespace graspd::ur
