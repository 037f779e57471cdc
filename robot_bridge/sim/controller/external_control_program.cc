#include "robot_bridge/sim/controller/external_control_program.h"

#include <cstdio>
#include <vector>

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kConnectTimeout{1000};
constexpr milliseconds kPointReadTimeout{1000};  // as the program's socket_read on points
constexpr milliseconds kMonitorPeriod{4};        // about the controller's 2 ms step

}  // namespace

ExternalControlProgram::ExternalControlProgram(SimulatedUrArm& arm,
                                               const ControlScriptParams& params, Hooks hooks)
    : arm_(arm), params_(params), hooks_(std::move(hooks)) {}

std::unique_ptr<ExternalControlProgram> ExternalControlProgram::Start(
    SimulatedUrArm& arm, const ControlScriptParams& params, Hooks hooks) {
  std::unique_ptr<ExternalControlProgram> program(
      new ExternalControlProgram(arm, params, std::move(hooks)));
  ExternalControlProgram* self = program.get();
  program->control_thread_ = std::thread([self] { self->Run(); });
  return program;
}

ExternalControlProgram::~ExternalControlProgram() { Stop(); }

void ExternalControlProgram::Stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_requested_ = true;
    reverse_.Shutdown();  // wakes the control thread's read
  }
  if (control_thread_.joinable()) control_thread_.join();
}

bool ExternalControlProgram::WaitUntilEnded(milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  return ended_cv_.wait_for(lock, timeout, [&] { return ended_; });
}

std::string ExternalControlProgram::end_reason() {
  std::lock_guard<std::mutex> lock(mu_);
  return end_reason_;
}

void ExternalControlProgram::Run() {
  std::string reason;
  const std::uint64_t stops_at_start = arm_.program_stops();
  auto connect = [&](net::TcpStream* stream, std::uint16_t port, const char* what) {
    if (stop_requested_) return false;
    Result<net::TcpStream> s = net::TcpStream::Connect(params_.host, port, kConnectTimeout);
    if (!s.ok()) {
      reason = std::string("cannot reach the bridge's ") + what + " port: " + s.error().message;
      return false;
    }
    std::lock_guard<std::mutex> lock(mu_);  // Stop() may shut the sockets down meanwhile
    *stream = std::move(s).value();
    if (stop_requested_) stream->Shutdown();
    return true;
  };
  // The sockets are assigned before any other thread of this program exists.
  if (connect(&reverse_, params_.reverse_port, "reverse") &&
      connect(&trajectory_, params_.trajectory_port, "trajectory") &&
      connect(&script_command_, params_.script_command_port, "script-command")) {
    arm_.SetProgramRunning(true);
    std::atomic<bool> helpers_stop{false};
    std::thread monitor([&] {
      while (!helpers_stop) {
        MonitorTrajectory();
        if (arm_.program_stops() != stops_at_start ||
            arm_.Snapshot().robot_mode != RobotMode::kRunning) {
          reverse_.Shutdown();  // the pendant's stop or power off ends the program
        }
        std::this_thread::sleep_for(kMonitorPeriod);
      }
    });
    std::thread script_commands([&] {
      while (!helpers_stop) ReadScriptCommands();
    });
    reason = ControlLoop();
    if (arm_.program_stops() != stops_at_start) reason = "stopped on the controller";
    if (arm_.Snapshot().robot_mode != RobotMode::kRunning) reason = "robot not running";
    {
      // Ending: the bridge learns it from the closed sockets, so no result is sent.
      std::lock_guard<std::mutex> lock(mu_);
      trajectory_active_ = false;
    }
    arm_.StopMotion();  // stopj
    helpers_stop = true;
    script_command_.Shutdown();
    monitor.join();
    script_commands.join();
    arm_.SetProgramRunning(false);
  }
  reverse_.Shutdown();
  trajectory_.Shutdown();
  script_command_.Shutdown();
  if (stop_requested_ && reason.empty()) reason = "stopped";
  std::fprintf(stderr, "graspd-ur-sim: external control program ended: %s\n", reason.c_str());
  running_ = false;
  std::lock_guard<std::mutex> lock(mu_);
  end_reason_ = reason;
  ended_ = true;
  ended_cv_.notify_all();
}

std::string ExternalControlProgram::ControlLoop() {
  milliseconds read_timeout(params_.read_timeout_ms);
  std::array<std::uint8_t, kReverseMessageBytes> bytes{};
  for (;;) {
    if (stop_requested_) return "stopped";
    MaybeError read = reverse_.ReadExact(bytes.data(), bytes.size(), read_timeout);
    if (read) {
      if (stop_requested_) return "stopped";
      if (read->code == ErrorCode::kDeadlineExceeded) {
        return "watchdog lapsed: no reverse message within " +
               std::to_string(read_timeout.count()) + " ms";
      }
      return "reverse connection: " + read->message;
    }
    const ReverseMessage message = DecodeReverseMessage(bytes);
    if (message.read_timeout_ms <= 0) {
      return "read timeout " + std::to_string(message.read_timeout_ms) +
             " ms refused (it would block forever)";
    }
    read_timeout = milliseconds(message.read_timeout_ms);
    switch (message.mode) {
      case ControlMode::kStopped:
        return "MODE_STOPPED";
      case ControlMode::kForward:
        if (TrajectoryActionOf(message) == TrajectoryAction::kStart) {
          StartTrajectory(TrajectoryPointCountOf(message));
        } else if (TrajectoryActionOf(message) == TrajectoryAction::kCancel) {
          CancelTrajectory();
        }
        break;
      case ControlMode::kIdle:
      case ControlMode::kUninitialized:
      case ControlMode::kServoj:
      case ControlMode::kSpeedj:
        CancelTrajectory();  // leaving MODE_FORWARD ends the trajectory
        break;
      default:
        return "unknown control mode " + std::to_string(static_cast<int>(message.mode));
    }
  }
}

void ExternalControlProgram::StartTrajectory(std::int32_t point_count) {
  CancelTrajectory();
  if (point_count <= 0 || point_count > kMaxTrajectoryPoints) {
    SendResult(TrajectoryResult::kFailure);
    return;
  }
  JointTrajectory trajectory;
  trajectory.reserve(static_cast<std::size_t>(point_count));
  double time_from_start_s = 0;
  bool decoded = true;
  std::array<std::uint8_t, kTrajectoryPointBytes> bytes{};
  for (std::int32_t i = 0; i < point_count; ++i) {
    if (trajectory_.ReadExact(bytes.data(), bytes.size(), kPointReadTimeout)) {
      SendResult(TrajectoryResult::kFailure);  // the points never came
      return;
    }
    Result<JointTrajectoryPoint> point = DecodeTrajectoryPoint(bytes, &time_from_start_s);
    if (!point.ok()) {
      decoded = false;  // keep reading: the stream stays in step
      continue;
    }
    trajectory.push_back(*point);
  }
  if (decoded && hooks_.on_trajectory) hooks_.on_trajectory(trajectory);
  std::string why;
  if (!decoded || !arm_.FollowTrajectory(trajectory, &why)) {
    if (!why.empty()) std::fprintf(stderr, "graspd-ur-sim: trajectory refused: %s\n", why.c_str());
    SendResult(TrajectoryResult::kFailure);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    trajectory_active_ = true;
  }
  if (hooks_.on_motion_command) hooks_.on_motion_command();
}

void ExternalControlProgram::CancelTrajectory() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!trajectory_active_) return;
  trajectory_active_ = false;
  arm_.StopMotion();
  const auto result = static_cast<std::int32_t>(TrajectoryResult::kCanceled);
  std::uint8_t out[4];
  PutInt32(result, out);
  trajectory_.WriteAll(std::span<const std::uint8_t>(out, 4));
}

void ExternalControlProgram::MonitorTrajectory() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!trajectory_active_ || arm_.Moving()) return;
  trajectory_active_ = false;
  const TrajectoryResult result =
      arm_.LastTrajectorySucceeded() ? TrajectoryResult::kSuccess : TrajectoryResult::kFailure;
  std::uint8_t out[4];
  PutInt32(static_cast<std::int32_t>(result), out);
  trajectory_.WriteAll(std::span<const std::uint8_t>(out, 4));
}

void ExternalControlProgram::SendResult(TrajectoryResult result) {
  std::lock_guard<std::mutex> lock(mu_);
  std::uint8_t out[4];
  PutInt32(static_cast<std::int32_t>(result), out);
  trajectory_.WriteAll(std::span<const std::uint8_t>(out, 4));
}

void ExternalControlProgram::ReadScriptCommands() {
  // Commands are fixed-size; ReadExact with a long poll keeps them whole
  // unless the bridge stalls mid-message, which only loses that command.
  std::array<std::uint8_t, kScriptCommandBytes> bytes{};
  MaybeError read = script_command_.ReadExact(bytes.data(), bytes.size(), milliseconds(100));
  if (read) {
    if (read->code != ErrorCode::kDeadlineExceeded) std::this_thread::sleep_for(milliseconds(10));
    return;
  }
  const DecodedScriptCommand command = DecodeScriptCommand(bytes);
  std::fprintf(stderr, "graspd-ur-sim: script command %d\n", command.command);
}

}  // namespace graspd::ur
