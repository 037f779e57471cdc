#include "robot_bridge/sim/arm/simulated_ur_arm.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void SetWhy(std::string* why, std::string text) {
  if (why != nullptr) *why = std::move(text);
}

}  // namespace

SimulatedUrArm::SimulatedUrArm(SimulatedUrArmConfig config) : config_(config) {
  start_ = Clock::now();
  last_step_ = start_;
  state_.actual_q = config_.initial_q;
  state_.target_q = config_.initial_q;
  state_.robot_mode = config_.initial_mode;
}

void SimulatedUrArm::Step() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
}

UrState SimulatedUrArm::Snapshot() {
  UrState state;
  {
    std::lock_guard<std::mutex> lock(mu_);
    StepLocked(Clock::now());
    state = state_;
  }
  // As the controller reports it: position (m) and rotation vector (rad), base frame.
  const Pose X_BF = UrForwardKinematics(state.actual_q, config_.dh);
  const Eigen::AngleAxisd rotation(X_BF.rotation());
  const Eigen::Vector3d r = rotation.axis() * rotation.angle();
  state.actual_TCP_pose = {
      X_BF.translation().x(), X_BF.translation().y(), X_BF.translation().z(), r.x(), r.y(), r.z()};
  return state;
}

void SimulatedUrArm::StepLocked(Clock::time_point now) {
  const double dt = Seconds(now - last_step_);
  last_step_ = now;
  state_.timestamp_s = Seconds(now - start_);
  if (!moving_ || dt <= 0) {
    if (!moving_) state_.actual_qd = JointVector{};
    return;
  }
  // The reference: linear interpolation from the joints at the start through
  // the waypoints; the drives chase it at no more than max_joint_speed.
  const double t = Seconds(now - trajectory_start_);
  JointVector reference = trajectory_.back().q;
  JointVector from = trajectory_origin_;
  double from_t = 0;
  for (const JointTrajectoryPoint& point : trajectory_) {
    if (t < point.time_from_start_s) {
      const double span = point.time_from_start_s - from_t;
      const double s = span > 0 ? (t - from_t) / span : 1.0;
      for (std::size_t j = 0; j < 6; ++j) reference[j] = from[j] + s * (point.q[j] - from[j]);
      break;
    }
    from = point.q;
    from_t = point.time_from_start_s;
  }
  const double max_step = config_.max_joint_speed_rad_s * dt;
  bool at_end = t >= trajectory_.back().time_from_start_s;
  for (std::size_t j = 0; j < 6; ++j) {
    const double before = state_.actual_q[j];
    const double step = std::clamp(reference[j] - before, -max_step, max_step);
    state_.actual_q[j] = before + step;
    state_.actual_qd[j] = step / dt;
    if (std::abs(trajectory_.back().q[j] - state_.actual_q[j]) > 1e-9) at_end = false;
  }
  state_.target_q = reference;
  for (std::size_t j = 0; j < 6; ++j) {
    if (state_.actual_q[j] < config_.min_q[j] || state_.actual_q[j] > config_.max_q[j]) {
      state_.actual_q[j] = std::clamp(state_.actual_q[j], config_.min_q[j], config_.max_q[j]);
      state_.safety_mode = SafetyMode::kProtectiveStop;
      moving_ = false;
      last_succeeded_ = false;
      state_.actual_qd = JointVector{};
      return;
    }
  }
  if (at_end) {
    state_.actual_q = trajectory_.back().q;
    state_.actual_qd = JointVector{};
    moving_ = false;
    last_succeeded_ = true;
  }
}

bool SimulatedUrArm::PowerOn(std::string* why) {
  std::unique_lock<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  if (state_.robot_mode == RobotMode::kPowerOff) {
    state_.robot_mode = RobotMode::kIdle;
    const std::function<void(RobotMode)> hook = mode_hook_;
    lock.unlock();
    if (hook) hook(RobotMode::kIdle);
    return true;
  }
  if (state_.robot_mode == RobotMode::kIdle || state_.robot_mode == RobotMode::kRunning) {
    return true;
  }
  SetWhy(why, std::string("cannot power on in mode ") + RobotModeName(state_.robot_mode));
  return false;
}

bool SimulatedUrArm::PowerOff() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  moving_ = false;
  last_succeeded_ = false;
  state_.actual_qd = JointVector{};
  state_.target_q = state_.actual_q;
  state_.robot_mode = RobotMode::kPowerOff;
  return true;
}

bool SimulatedUrArm::BrakeRelease(std::string* why) {
  std::unique_lock<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  if (state_.robot_mode == RobotMode::kIdle || state_.robot_mode == RobotMode::kRunning) {
    state_.robot_mode = RobotMode::kRunning;
    const std::function<void(RobotMode)> hook = mode_hook_;
    lock.unlock();
    if (hook) hook(RobotMode::kRunning);
    return true;
  }
  SetWhy(why, std::string("cannot release the brakes in mode ") + RobotModeName(state_.robot_mode));
  return false;
}

bool SimulatedUrArm::UnlockProtectiveStop(std::string* why) {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  if (state_.safety_mode == SafetyMode::kProtectiveStop ||
      state_.safety_mode == SafetyMode::kNormal) {
    state_.safety_mode = SafetyMode::kNormal;
    return true;
  }
  SetWhy(why, std::string("cannot unlock in safety mode ") + SafetyModeName(state_.safety_mode));
  return false;
}

void SimulatedUrArm::SetProgramRunning(bool running) {
  std::lock_guard<std::mutex> lock(mu_);
  state_.program_running = running;
}

void SimulatedUrArm::StopProgram() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  if (moving_) last_succeeded_ = false;
  moving_ = false;
  state_.actual_qd = JointVector{};
  state_.target_q = state_.actual_q;
  ++program_stops_;
}

std::uint64_t SimulatedUrArm::program_stops() {
  std::lock_guard<std::mutex> lock(mu_);
  return program_stops_;
}

bool SimulatedUrArm::FollowTrajectory(const JointTrajectory& trajectory, std::string* why) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = Clock::now();
  StepLocked(now);
  if (state_.robot_mode != RobotMode::kRunning) {
    SetWhy(why, std::string("robot mode is ") + RobotModeName(state_.robot_mode));
    return false;
  }
  if (state_.safety_mode != SafetyMode::kNormal) {
    SetWhy(why, std::string("safety mode is ") + SafetyModeName(state_.safety_mode));
    return false;
  }
  if (trajectory.empty()) {
    SetWhy(why, "empty trajectory");
    return false;
  }
  double previous_t = 0;
  for (const JointTrajectoryPoint& point : trajectory) {
    bool finite = std::isfinite(point.time_from_start_s);
    for (double q : point.q) finite = finite && std::isfinite(q);
    if (!finite || point.time_from_start_s < previous_t) {
      SetWhy(why, "waypoints must be finite with non-decreasing times");
      return false;
    }
    previous_t = point.time_from_start_s;
  }
  trajectory_ = trajectory;
  trajectory_origin_ = state_.actual_q;
  trajectory_start_ = now;
  moving_ = true;
  last_succeeded_ = false;
  return true;
}

void SimulatedUrArm::StopMotion() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  if (moving_) last_succeeded_ = false;
  moving_ = false;
  state_.actual_qd = JointVector{};
  state_.target_q = state_.actual_q;
}

bool SimulatedUrArm::Moving() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  return moving_;
}

bool SimulatedUrArm::LastTrajectorySucceeded() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  return last_succeeded_;
}

void SimulatedUrArm::TriggerProtectiveStop() {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  state_.safety_mode = SafetyMode::kProtectiveStop;
  if (moving_) last_succeeded_ = false;
  moving_ = false;
  state_.actual_qd = JointVector{};
  state_.target_q = state_.actual_q;
}

void SimulatedUrArm::ReportSafetyMode(SafetyMode mode) {
  std::lock_guard<std::mutex> lock(mu_);
  StepLocked(Clock::now());
  state_.safety_mode = mode;
}

void SimulatedUrArm::SetModeChangeHook(std::function<void(RobotMode)> hook) {
  std::lock_guard<std::mutex> lock(mu_);
  mode_hook_ = std::move(hook);
}

}  // namespace graspd::ur
