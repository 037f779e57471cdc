#include "robot_bridge/sim/controller/ur_controller_sim.h"

#include <cstdio>

namespace graspd::ur {

Result<std::unique_ptr<UrControllerSim>> UrControllerSim::Start(
    const UrControllerSimConfig& config) {
  std::unique_ptr<UrControllerSim> sim(new UrControllerSim());
  sim->arm_ = std::make_unique<SimulatedUrArm>(config.arm);
  PrimaryVersion version;
  version.major = static_cast<std::uint8_t>(kSimulatedControllerVersion.major);
  version.minor = static_cast<std::uint8_t>(kSimulatedControllerVersion.minor);
  version.bugfix = static_cast<std::int32_t>(kSimulatedControllerVersion.bugfix);
  version.build = static_cast<std::int32_t>(kSimulatedControllerVersion.build);
  version.build_date = "22-03-2022, 10:08:22";
  UrControllerSim* self = sim.get();
  auto on_script = [self](const std::string& script) { self->OnScript(script); };
  auto rtde = RtdeServer::Start(*sim->arm_, config.host, config.rtde_port);
  if (!rtde.ok()) return rtde.error();
  sim->rtde_ = std::move(rtde).value();
  auto dashboard = DashboardServer::Start(*sim->arm_, config.host, config.dashboard_port);
  if (!dashboard.ok()) return dashboard.error();
  sim->dashboard_ = std::move(dashboard).value();
  auto primary = PrimaryInterfaceServer::Start(*sim->arm_, config.host, config.primary_port,
                                               version, on_script);
  if (!primary.ok()) return primary.error();
  sim->primary_ = std::move(primary).value();
  auto secondary = PrimaryInterfaceServer::Start(*sim->arm_, config.host, config.secondary_port,
                                                 version, on_script);
  if (!secondary.ok()) return secondary.error();
  sim->secondary_ = std::move(secondary).value();
  return sim;
}

UrControllerSim::~UrControllerSim() {
  // Servers first (their threads call OnScript and read the arm), then the program.
  secondary_.reset();
  primary_.reset();
  dashboard_.reset();
  rtde_.reset();
  std::lock_guard<std::mutex> lock(mu_);
  program_.reset();
}

void UrControllerSim::OnScript(const std::string& script) {
  std::lock_guard<std::mutex> lock(mu_);
  ++scripts_received_;
  std::optional<Result<ControlScriptParams>> ours = ParseControlScript(script);
  if (!ours) {
    if (script.rfind("stopj(", 0) == 0) arm_->StopMotion();
    if (script.rfind("powerdown()", 0) == 0) arm_->PowerOff();
    return;
  }
  if (!ours->ok()) {
    std::fprintf(stderr, "graspd-ur-sim: control program rejected: %s\n",
                 ours->error().ToString().c_str());
    return;
  }
  if (program_) {  // a new program replaces the running one
    program_->Stop();
    last_end_reason_ = program_->end_reason();
    program_.reset();
  }
  if (arm_->Snapshot().robot_mode != RobotMode::kRunning) {
    last_end_reason_ = "not started: the robot is not running (power on, brake release)";
    std::fprintf(stderr, "graspd-ur-sim: %s\n", last_end_reason_.c_str());
    return;
  }
  ExternalControlProgram::Hooks hooks;
  hooks.on_motion_command = [this] { OnMotionCommand(); };
  hooks.on_trajectory = [this](const JointTrajectory& trajectory) {
    std::lock_guard<std::mutex> motion_lock(motion_mu_);
    last_trajectory_ = trajectory;
  };
  program_ = ExternalControlProgram::Start(*arm_, ours->value(), std::move(hooks));
}

void UrControllerSim::OnMotionCommand() {
  // On the program's thread; OnScript may hold mu_ while joining that thread.
  std::lock_guard<std::mutex> lock(motion_mu_);
  ++motion_commands_;
  if (!first_motion_) first_motion_ = std::chrono::steady_clock::now();
}

void UrControllerSim::TriggerProtectiveStop() { arm_->TriggerProtectiveStop(); }

void UrControllerSim::ReportSafetyMode(SafetyMode mode) { arm_->ReportSafetyMode(mode); }

void UrControllerSim::PauseRtde(bool paused) { rtde_->PauseSending(paused); }

JointTrajectory UrControllerSim::last_trajectory() {
  std::lock_guard<std::mutex> lock(motion_mu_);
  return last_trajectory_;
}

void UrControllerSim::DropConnections() {
  rtde_->DropConnections();
  dashboard_->DropConnections();
  primary_->DropConnections();
  secondary_->DropConnections();
  std::lock_guard<std::mutex> lock(mu_);
  if (program_) program_->Stop();
}

std::optional<std::chrono::steady_clock::time_point> UrControllerSim::first_motion_command_time() {
  std::lock_guard<std::mutex> lock(motion_mu_);
  return first_motion_;
}

std::size_t UrControllerSim::motion_commands_received() {
  std::lock_guard<std::mutex> lock(motion_mu_);
  return motion_commands_;
}

bool UrControllerSim::program_running() {
  std::lock_guard<std::mutex> lock(mu_);
  return program_ && program_->running();
}

std::string UrControllerSim::last_program_end_reason() {
  std::lock_guard<std::mutex> lock(mu_);
  if (program_ && !program_->running()) return program_->end_reason();
  return last_end_reason_;
}

std::size_t UrControllerSim::scripts_received() {
  std::lock_guard<std::mutex> lock(mu_);
  return scripts_received_;
}

}  // namespace graspd::ur
