#include "robot_bridge/ur/arm/ur_arm_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
enum class CancelReason : int {
  kNone,
  kStopFlag,
  kStopCall,
  kProtectiveStop,
  kSafetyStop,  // any other safety mode than NORMAL / REDUCED
  kStale,       // no RTDE sample for 3 periods
  kLinkLost,
};

bool MayMove(SafetyMode mode) {
  return mode == SafetyMode::kNormal || mode == SafetyMode::kReduced;
}

Error Stopped() { return Error{ErrorCode::kCancelled, "", "stopped"}; }

std::string Format(const char* format, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}

// Execute waits at most this long for a sample that shows the arm at the
// trajectory's start (it may still settle from the previous motion).
constexpr milliseconds kStartSettle{100};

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
                                              const std::string& what,
                                              const std::function<bool()>& stop) {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    const auto now = Clock::now();
    const bool fresh = latest_ && now - latest_at_ <= config_.state_max_age;
    if (fresh && latest_at_ > since && done(*latest_)) return *latest_;
    if (stop && stop()) return Stopped();
    if (now >= deadline || stopping_) {
      std::string seen = !fresh ? (rtde_connected_ ? "no fresh RTDE state" : "RTDE not connected")
                                : std::string("robot mode ") + RobotModeName(latest_->robot_mode) +
                                      ", safety " + SafetyModeName(latest_->safety_mode);
      return Error{ErrorCode::kDeadlineExceeded, "",
                   "timed out waiting for " + what + " (" + seen + ")"};
    }
    sample_arrived_.wait_until(lock, std::min(deadline, now + milliseconds(stop ? 10 : 50)));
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

MaybeError UrArmController::EnsureReady(const ReadyOptions& options,
                                        const std::atomic<bool>& stop) {
  stop_requested_.store(false);  // a Stop() from an earlier job is not this one's
  const auto stopped = [&] { return stop.load() || stop_requested_.load(); };
  const auto start = Clock::now();
  const auto deadline = start + options.timeout;
  auto state =
      WaitForState([](const UrState&) { return true; }, start, deadline, "RTDE state", stopped);
  if (!state.ok()) return state.error();
  if (state->safety_mode == SafetyMode::kProtectiveStop) return NotReady("protective stop");
  if (!MayMove(state->safety_mode)) {
    return NotReady(std::string("safety mode ") + SafetyModeName(state->safety_mode));
  }
  if (state->robot_mode != RobotMode::kRunning) {
    if (!options.power_on) {
      return NotReady(std::string("not RUNNING (robot mode ") + RobotModeName(state->robot_mode) +
                      "): power it on and release the brakes at the pendant, or set "
                      "auto_enable: true for this arm in the cell file");
    }
    if (state->robot_mode != RobotMode::kIdle) {
      if (stopped()) return Stopped();
      if (auto e = Dashboard([](DashboardClient& d) { return d.PowerOn(); })) return e;
      const auto powered_at = Clock::now();
      auto idle = WaitForState(
          [](const UrState& s) {
            return s.robot_mode == RobotMode::kIdle || s.robot_mode == RobotMode::kRunning;
          },
          powered_at, deadline, "robot mode IDLE", stopped);
      if (!idle.ok()) return idle.error();
    }
    // The last moment to keep the brakes applied: after this the arm can move.
    if (stopped()) return Stopped();
    if (auto e = Dashboard([](DashboardClient& d) { return d.BrakeRelease(); })) return e;
    const auto released_at = Clock::now();
    auto running =
        WaitForState([](const UrState& s) { return s.robot_mode == RobotMode::kRunning; },
                     released_at, deadline, "robot mode RUNNING", stopped);
    if (!running.ok()) return running.error();
  }
  if (stopped()) return Stopped();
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

Clock::duration UrArmController::StaleAfter() const {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(3.0 / config_.rtde_frequency_hz));
}

MaybeError UrArmController::CheckStart(const JointTrajectory& trajectory) {
  const JointVector& q0 = trajectory.front().q;
  auto gap_of = [&](const UrState& s, int* worst) {
    double gap = 0;
    int at = 0;
    for (int j = 0; j < 6; ++j) {
      double g = std::abs(q0[j] - s.actual_q[j]);
      if (!std::isfinite(g)) g = INFINITY;
      if (g > gap) {
        gap = g;
        at = j;
      }
    }
    if (worst != nullptr) *worst = at;
    return gap;
  };
  // Joints read for this call: samples that arrived after it began (the arm
  // may still be settling from the previous motion for a few of them).
  const auto since = Clock::now();
  auto state = WaitForState(
      [&](const UrState& s) { return gap_of(s, nullptr) <= kTrajectoryStartToleranceRad; }, since,
      since + kStartSettle, "the trajectory's start");
  if (!state.ok()) {
    state = WaitForState([](const UrState&) { return true; }, since, since + config_.state_max_age,
                         "a fresh RTDE state");
    if (!state.ok()) return NotReady(state.error().message);
  }
  if (state->safety_mode == SafetyMode::kProtectiveStop) return NotReady("protective stop");
  if (!MayMove(state->safety_mode)) {
    return NotReady(std::string("safety mode ") + SafetyModeName(state->safety_mode));
  }
  int worst = 0;
  const double gap = gap_of(*state, &worst);
  if (!(gap <= kTrajectoryStartToleranceRad)) {
    return InvalidArgument("trajectory[0].q[" + std::to_string(worst) + "]",
                           Format("starts %.4f rad from the arm's joints (at most %.4f rad); "
                                  "nothing was sent",
                                  gap, kTrajectoryStartToleranceRad));
  }
  // The program moves from the arm's joints to each point in its segment's
  // duration: every one must be positive and within the caps.
  const double cap = config_.caps.max_joint_speed_rad_s;
  JointVector q_prev = state->actual_q;
  double t_prev = 0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const JointTrajectoryPoint& point = trajectory[i];
    const std::string at = "trajectory[" + std::to_string(i) + "]";
    if (i == 0 && point.time_from_start_s == 0) continue;  // the start itself, not sent
    const double dt = point.time_from_start_s - t_prev;
    if (!std::isfinite(point.time_from_start_s) || !(dt > 0)) {
      return InvalidArgument(at + ".time_from_start_s",
                             "every point needs a positive duration after the previous one");
    }
    for (int j = 0; j < 6; ++j) {
      const std::string q_field = at + ".q[" + std::to_string(j) + "]";
      const double speed = std::abs(point.q[j] - q_prev[j]) / dt;
      if (!std::isfinite(point.q[j]) || !std::isfinite(point.qd[j])) {
        return InvalidArgument(q_field, "not finite");
      }
      if (speed > cap * (1 + 1e-6) || std::abs(point.qd[j]) > cap * (1 + 1e-6)) {
        return InvalidArgument(
            q_field, Format("joint speed %.3f rad/s over the segment above the cap %.3f rad/s",
                            std::max(speed, std::abs(point.qd[j])), cap));
      }
    }
    q_prev = point.q;
    t_prev = point.time_from_start_s;
  }
  return std::nullopt;
}

MaybeError UrArmController::Execute(const JointTrajectory& input, const std::atomic<bool>& stop) {
  if (!external_control_->robot_connected()) return NotReady("robot program not connected");
  if (input.empty()) return InvalidArgument("trajectory", "no waypoints");
  if (MaybeError e = CheckStart(input)) return e;
  // Point 0 at t = 0 is where the arm is (checked above): the program starts
  // its first segment there, so it is not sent (it would run as a bare movej
  // at the controller's default speed).
  const JointTrajectory trajectory(input.begin() + (input.front().time_from_start_s == 0 ? 1 : 0),
                                   input.end());
  if (trajectory.empty()) return std::nullopt;  // already there
  stop_requested_.store(false);

  std::atomic<bool> cancel{false};
  std::atomic<int> reason{static_cast<int>(CancelReason::kNone)};
  std::atomic<bool> finished{false};
  SafetyMode seen_mode = SafetyMode::kNormal;  // written by the watcher before `cancel`
  const Clock::duration stale_after = StaleAfter();
  // Watches the stop flags and RTDE while the motion runs; any of them
  // cancels the trajectory on the robot. No sample for 3 periods is as bad as
  // no link: the motion would go on unseen.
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
      } else if (!latest_ || Clock::now() - latest_at_ > stale_after) {
        why = CancelReason::kStale;
      } else if (latest_->safety_mode == SafetyMode::kProtectiveStop) {
        why = CancelReason::kProtectiveStop;
      } else if (!MayMove(latest_->safety_mode)) {
        why = CancelReason::kSafetyStop;
        seen_mode = latest_->safety_mode;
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
    case CancelReason::kSafetyStop:
      external_control_->StopMotion();  // not only the controller's stop: ours too
      return NotReady(std::string("safety mode ") + SafetyModeName(seen_mode));
    case CancelReason::kStale:
      external_control_->StopMotion();  // no state to watch the motion with
      return NotReady(
          "RTDE state stale: no sample for " +
          std::to_string(std::chrono::duration_cast<milliseconds>(stale_after).count()) +
          " ms (3 periods)");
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
