#pragma once
// The whole simulated Universal Robots controller over one SimulatedUrArm:
// RTDE (30004), primary (30001) and secondary (30002) interfaces, Dashboard
// (29999). URScript received on the primary or secondary port is "run": our
// external-control program (control_script.h) starts an
// ExternalControlProgram (replacing a running one, as a new program does on
// the controller; refused unless the arm is RUNNING); the single lines
// "stopj(...)" and "powerdown()" act on the arm; anything else is accepted and
// ignored. Ports 0 = ephemeral (tests). Thread-safe; the destructor stops the
// program and every server.

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "robot_bridge/sim/arm/simulated_ur_arm.h"
#include "robot_bridge/sim/controller/external_control_program.h"
#include "robot_bridge/sim/controller/primary_interface_server.h"
#include "robot_bridge/sim/dashboard/dashboard_server.h"
#include "robot_bridge/sim/rtde/rtde_server.h"

namespace graspd::ur {

struct UrControllerSimConfig {
  std::string host = "127.0.0.1";
  std::uint16_t rtde_port = 30004;
  std::uint16_t primary_port = 30001;
  std::uint16_t secondary_port = 30002;
  std::uint16_t dashboard_port = 29999;
  SimulatedUrArmConfig arm;
};

class UrControllerSim {
 public:
  // kInternal naming the address when a port is taken.
  static Result<std::unique_ptr<UrControllerSim>> Start(const UrControllerSimConfig& config);
  ~UrControllerSim();
  UrControllerSim(const UrControllerSim&) = delete;
  UrControllerSim& operator=(const UrControllerSim&) = delete;

  std::uint16_t rtde_port() const { return rtde_->port(); }
  std::uint16_t primary_port() const { return primary_->port(); }
  std::uint16_t secondary_port() const { return secondary_->port(); }
  std::uint16_t dashboard_port() const { return dashboard_->port(); }
  SimulatedUrArm& arm() { return *arm_; }

  void TriggerProtectiveStop();
  // Fault injection: RTDE reports `mode`, motion goes on (SimulatedUrArm::ReportSafetyMode).
  void ReportSafetyMode(SafetyMode mode);
  // Fault injection: RTDE stays connected but sends nothing while paused.
  void PauseRtde(bool paused);
  // Closes every client connection of every server and ends the running
  // program (its links to the bridge close too); the servers keep accepting.
  void DropConnections();

  // When the first / how many TRAJECTORY_STARTs set the arm moving.
  std::optional<std::chrono::steady_clock::time_point> first_motion_command_time();
  std::size_t motion_commands_received();
  // The last trajectory the program received, times as on the wire (each
  // point's time = the sum of the segment durations sent); empty before one.
  JointTrajectory last_trajectory();
  // The external-control program is running (connected back to the bridge).
  bool program_running();
  // Why the last program ended; empty when none has.
  std::string last_program_end_reason();
  std::size_t scripts_received();

 private:
  UrControllerSim() = default;
  void OnScript(const std::string& script);
  void OnMotionCommand();

  std::unique_ptr<SimulatedUrArm> arm_;
  std::mutex mu_;
  std::unique_ptr<ExternalControlProgram> program_;
  std::string last_end_reason_;
  std::size_t scripts_received_ = 0;
  std::mutex motion_mu_;  // separate: the program's thread reports motion while mu_ may be held
  std::size_t motion_commands_ = 0;
  std::optional<std::chrono::steady_clock::time_point> first_motion_;
  JointTrajectory last_trajectory_;  // guarded by motion_mu_
  // Servers last: destroyed first, before what their threads use.
  std::unique_ptr<RtdeServer> rtde_;
  std::unique_ptr<DashboardServer> dashboard_;
  std::unique_ptr<PrimaryInterfaceServer> primary_;
  std::unique_ptr<PrimaryInterfaceServer> secondary_;
};

}  // namespace graspd::ur
