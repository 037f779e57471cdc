#include "robot_bridge/ur/arm/ur_arm_controller.h"

#include <algorithm>
#include <functional>

#include "robot_bridge/ur/arm/ur_arm_state.h"
#include "robot_bridge/ur/primary/primary_client.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kReconnectPause{200};
constexpr milliseconds kReceiveTimeout{200};
constexpr milliseconds kWatchPoll{10};

Error NotReady(std::string message) {
  return Error{ErrorCode::kFailedPrecondition, "", std::move(message)};
}

// A reply that is not the expected one (as opposed to a broken link).
bool IsRefusal(const Error& e) { return e.message.rfind("dashboard '", 0) == 0; }

// Why Execute's watcher cancelled the motion.
enum class CancelReason : int { kNone, kStopFlag, kStopCall, kProtectiveStop, kLinkLost };

}  // namespace

Result<std::unique_ptr<UrArmController>> UrArmController::Create(
    const UrArmControllerConfig& config) {
  if (!(config.rtde_frequency_hz > 0 && config.rtde_frequency_hz <= rtde::kMaxFrequencyHz)) {
    return InvalidArgument("rtde_frequency_hz", "must be in (0, 500] Hz");
  }
  auto external = ExternalControl::Listen(config.external_control);
  if (!external.ok()) return external.error();
  std::unique_ptr<UrArmController> arm(new UrArmController(config));
  arm->external_control_ = std::move(*external);
  arm->reader_ = std::thread([a = arm.get()] { a->ReadStates(); });
  return arm;
}

UrArmController::~UrArmController() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
    if (rtde_) rtde_->Shutdown();
    sample_arrived_.notify_all();
  }
  if (reader_.joinable()) reader_.join();
}

void UrArmController::ReadStates() {
  RtdeClientConfig rtde_config;
  rtde_config.host = config_.host;
  rtde_config.port = config_.rtde_port;
  rtde_config.frequency_hz = config_.rtde_frequency_hz;
  rtde_config.timeout = config_.connect_timeout;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) return;
    }
    auto connected = RtdeClient::Connect(rtde_config);
    if (!connected.ok()) {
      std::unique_lock<std::mutex> lock(mu_);
      sample_arrived_.wait_for(lock, kReconnectPause, [&] { return stopping_; });
      continue;
    }
    std::shared_ptr<RtdeClient> client = std::move(*connected);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) return;
      rtde_ = client;
      rtde_connected_ = true;
      controller_version_ = client->controller_version();
    }
    for (;;) {
      Result<UrState> state = client->Receive(kReceiveTimeout);
      std::lock_guard<std::mutex> lock(mu_);
      if (state.ok()) {
        latest_ = *state;
        latest_at_ = Clock::now();
        sample_arrived_.notify_all();
        continue;
      }
      if (stopping_ || state.error().code != ErrorCode::kDeadlineExceeded) break;
    }
    std::lock_guard<std::mutex> lock(mu_);
    rtde_.reset();
    rtde_connected_ = false;
    sample_arrived_.notify_all();
  }
}

Result<UrState> UrArmController::LatestUrState() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!latest_ || Clock::now() - latest_at_ > config_.state_max_age) {
    return NotReady(rtde_connected_ ? "no RTDE state in the last " +
                                          std::to_string(config_.state_max_age.count()) + " ms"
                                    : "RTDE not connected");
  }
  return *latest_;
}

Result<ArmState> UrArmController::State() {
  Result<UrState> state = LatestUrState();
  if (!state.ok()) return state.error();
  return ToArmState(*state);
}

std::string UrArmController::controller_version() {
  std::lock_guard<std::mutex> lock(mu_);
  return controller_version_;
}

Result<UrState> UrArmController::WaitForState(const std::function<bool(const UrState&)>& done,
                                              Clock::time_point since, Clock::time_point deadline,
                                              const std::string& what) {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    const auto now = Clock::now();
    const bool fresh = latest_ && now - latest_at_ <= config_.state_max_age;
    if (fresh && latest_at_ > since && done(*latest_)) return *latest_;
    if (now >= deadline || stopping_) {
      std::string seen = !fresh ? (rtde_connected_ ? "no fresh RTDE state" : "RTDE not connected")
                                : std::string("robot mode ") + RobotModeName(latest_->robot_mode) +
                                      ", safety " + SafetyModeName(latest_->safety_mode);
      return Error{ErrorCode::kDeadlineExceeded, "",
                   "timed out waiting for " + what + " (" + seen + ")"};
    }
    sample_arrived_.wait_until(lock, std::min(deadline, now + milliseconds(50)));
  }
}

MaybeError UrArmController::Dashboard(const std::function<MaybeError(DashboardClient&)>& command) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (!dashboard_) {
      auto connected =
          DashboardClient::Connect(config_.host, config_.dashboard_port, config_.connect_timeout);
      if (!connected.ok()) return connected.error();
      dashboard_ = std::move(*connected);
    }
    MaybeError error = command(*dashboard_);
    if (!error || IsRefusal(*error)) return error;
    dashboard_.reset();  // a dropped or desynchronised link: reconnect once
    if (attempt == 1) return error;
  }
  return std::nullopt;
}

MaybeError UrArmController::StartProgram(Clock::time_point deadline) {
  auto primary =
      PrimaryClient::Connect(config_.host, config_.primary_port, config_.connect_timeout);
  if (!primary.ok()) return primary.error();
  if (MaybeError error = (*primary)->SendScript(external_control_->ControlScript())) return error;
  (*primary)->Close();
  const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
  return external_control_->WaitForRobot(std::max(left, milliseconds(0)));
}

MaybeError UrArmController::EnsureReady(milliseconds timeout) {
  const auto start = Clock::now();
  const auto deadline = start + timeout;
  auto state = WaitForState([](const UrState&) { return true; }, start, deadline, "RTDE state");
  if (!state.ok()) return state.error();
  if (state->safety_mode == SafetyMode::kProtectiveStop) return NotReady("protective stop");
  if (state->safety_mode != SafetyMode::kNormal && state->safety_mode != SafetyMode::kReduced) {
    return NotReady(std::string("safety mode ") + SafetyModeName(state->safety_mode));
  }
  if (state->robot_mode != RobotMode::kRunning) {
    if (state->robot_mode != RobotMode::kIdle) {
      if (auto e = Dashboard([](DashboardClient& d) { return d.PowerOn(); })) return e;
      const auto powered_at = Clock::now();
      auto idle = WaitForState(
          [](const UrState& s) {
            return s.robot_mode == RobotMode::kIdle || s.robot_mode == RobotMode::kRunning;
          },
          powered_at, deadline, "robot mode IDLE");
      if (!idle.ok()) return idle.error();
    }
    if (auto e = Dashboard([](DashboardClient& d) { return d.BrakeRelease(); })) return e;
    const auto released_at = Clock::now();
    auto running =
        WaitForState([](const UrState& s) { return s.robot_mode == RobotMode::kRunning; },
                     released_at, deadline, "robot mode RUNNING");
    if (!running.ok()) return running.error();
  }
  if (external_control_->robot_connected()) return std::nullopt;
  return StartProgram(deadline);
}

MaybeError UrArmController::UnlockProtectiveStop(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  if (auto e = Dashboard([](DashboardClient& d) { return d.CloseSafetyPopup(); })) return e;
  if (auto e = Dashboard([](DashboardClient& d) { return d.UnlockProtectiveStop(); })) return e;
  auto normal = WaitForState([](const UrState& s) { return s.safety_mode == SafetyMode::kNormal; },
                             Clock::now(), deadline, "safety NORMAL");
  if (!normal.ok()) return normal.error();
  return std::nullopt;
}

MaybeError UrArmController::Execute(const JointTrajectory& trajectory,
                                    const std::atomic<bool>& stop) {
  if (!external_control_->robot_connected()) return NotReady("robot program not connected");
  auto state = LatestUrState();
  if (!state.ok()) return state.error();
  if (state->safety_mode == SafetyMode::kProtectiveStop) return NotReady("protective stop");
  if (trajectory.empty()) return InvalidArgument("trajectory", "no waypoints");
  stop_requested_.store(false);

  std::atomic<bool> cancel{false};
  std::atomic<int> reason{static_cast<int>(CancelReason::kNone)};
  std::atomic<bool> finished{false};
  // Watches the stop flags and RTDE while the motion runs; any of them
  // cancels the trajectory on the robot.
  std::thread watcher([&] {
    std::unique_lock<std::mutex> lock(mu_);
    while (!finished.load()) {
      CancelReason why = CancelReason::kNone;
      if (stop.load()) {
        why = CancelReason::kStopFlag;
      } else if (stop_requested_.load()) {
        why = CancelReason::kStopCall;
      } else if (!rtde_connected_) {
        why = CancelReason::kLinkLost;
      } else if (latest_ && latest_->safety_mode == SafetyMode::kProtectiveStop) {
        why = CancelReason::kProtectiveStop;
      }
      if (why != CancelReason::kNone) {
        reason.store(static_cast<int>(why));
        cancel.store(true);
        return;
      }
      sample_arrived_.wait_for(lock, kWatchPoll);
    }
  });
  const auto duration = std::chrono::duration_cast<milliseconds>(
      std::chrono::duration<double>(trajectory.back().time_from_start_s));
  Result<TrajectoryResult> result =
      external_control_->ExecuteTrajectory(trajectory, cancel, duration + config_.execute_margin);
  finished.store(true);
  sample_arrived_.notify_all();
  watcher.join();

  auto why = static_cast<CancelReason>(reason.load());
  // A stop may end the program before the watcher's next look.
  if (why == CancelReason::kNone && stop.load()) why = CancelReason::kStopFlag;
  if (why == CancelReason::kNone && stop_requested_.load()) why = CancelReason::kStopCall;
  const bool confirmed = result.ok();
  switch (why) {
    case CancelReason::kProtectiveStop:
      return NotReady("protective stop");
    case CancelReason::kStopFlag:
    case CancelReason::kStopCall:
      if (!confirmed) external_control_->StopMotion();
      return Error{ErrorCode::kCancelled, "", "stopped"};
    case CancelReason::kLinkLost:
      external_control_->StopMotion();  // no state to watch the motion with
      return NotReady("connection closed");
    case CancelReason::kNone:
      break;
  }
  if (result.ok() && *result == TrajectoryResult::kSuccess) return std::nullopt;
  // The robot ended it: a protective stop or a dropped link usually shows on
  // RTDE or the program's sockets just after the result.
  if (MaybeError explained = ExplainRobotEnd(Clock::now())) return explained;
  if (!result.ok()) {
    if (result.error().code == ErrorCode::kFailedPrecondition) return NotReady("connection closed");
    return result.error();
  }
  if (*result == TrajectoryResult::kCanceled) {
    return Error{ErrorCode::kCancelled, "", "the robot cancelled the trajectory"};
  }
  return Error{ErrorCode::kInternal, "", "the robot reported the trajectory failed"};
}

MaybeError UrArmController::ExplainRobotEnd(Clock::time_point since) {
  constexpr milliseconds kLinkGrace{100};
  const auto give_up = since + std::max(kLinkGrace, 3 * config_.state_max_age / 2);
  bool sampled_after = false;
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    if (!rtde_connected_) return NotReady("connection closed");
    if (latest_ && latest_at_ > since && !sampled_after) {
      if (latest_->safety_mode == SafetyMode::kProtectiveStop) return NotReady("protective stop");
      sampled_after = true;
    }
    lock.unlock();
    const bool program_connected = external_control_->robot_connected();
    lock.lock();
    if (!program_connected) return NotReady("connection closed");
    const auto now = Clock::now();
    if ((sampled_after && now >= since + kLinkGrace) || now >= give_up) return std::nullopt;
    sample_arrived_.wait_for(lock, milliseconds(5));
  }
}

void UrArmController::Stop() {
  stop_requested_.store(true);
  external_control_->StopMotion();
}

}  // namespace graspd::ur
