#include "robot_bridge/ur/external_control/external_control.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "robot_bridge/ur/external_control/control_script.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kAcceptPoll{50};
constexpr milliseconds kReadPoll{10};
constexpr milliseconds kCancelGrace{1000};

Error NotConnected() {
  return Error{ErrorCode::kFailedPrecondition, "", "robot program not connected"};
}
// True when the peer has closed (or reset) the connection; never blocks.
bool PeerClosed(int fd) {
  pollfd p{fd, static_cast<short>(POLLIN | POLLRDHUP), 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  return (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) != 0;
}

Error ConnectionClosed() { return Error{ErrorCode::kFailedPrecondition, "", "connection closed"}; }

// The numeric form of an address; IPv4-mapped IPv6 as plain IPv4, so that
// either form of one peer compares equal.
std::string Numeric(const sockaddr* address) {
  char text[INET6_ADDRSTRLEN] = {};
  if (address->sa_family == AF_INET) {
    ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(address)->sin_addr, text,
                sizeof(text));
  } else if (address->sa_family == AF_INET6) {
    const in6_addr& a = reinterpret_cast<const sockaddr_in6*>(address)->sin6_addr;
    if (IN6_IS_ADDR_V4MAPPED(&a)) {
      ::inet_ntop(AF_INET, &a.s6_addr[12], text, sizeof(text));
    } else {
      ::inet_ntop(AF_INET6, &a, text, sizeof(text));
    }
  }
  return text;
}

// Every address `host` resolves to, numeric; empty when it does not resolve.
std::vector<std::string> Resolve(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  std::vector<std::string> addresses;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0) return addresses;
  for (const addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const std::string numeric = Numeric(a->ai_addr);
    if (!numeric.empty() &&
        std::find(addresses.begin(), addresses.end(), numeric) == addresses.end()) {
      addresses.push_back(numeric);
    }
  }
  ::freeaddrinfo(found);
  return addresses;
}

const char* PortName(int port) {
  switch (port) {
    case 0:
      return "reverse";
    case 1:
      return "trajectory";
    default:
      return "script-command";
  }
}

}  // namespace

ExternalControl::ExternalControl(const ExternalControlConfig& config) : config_(config) {}

Result<std::unique_ptr<ExternalControl>> ExternalControl::Listen(
    const ExternalControlConfig& config) {
  // A zero watchdog would tell the robot to block forever on the reverse socket.
  GRASPD_CHECK_MSG(config.watchdog.count() > 0, "external-control watchdog must be > 0");
  GRASPD_CHECK_MSG(config.keepalive_period.count() > 0 && config.keepalive_period < config.watchdog,
                   "keepalive period must be > 0 and shorter than the watchdog");
  if (!MakeControlScript({config.robot_reachable_host, 1, 1, 1, 1}).ok()) {
    return InvalidArgument("robot_reachable_host",
                           "'" + config.robot_reachable_host + "' is not a host name or address");
  }
  std::unique_ptr<ExternalControl> control(new ExternalControl(config));
  control->robot_addresses_ = Resolve(config.robot_host);
  if (control->robot_addresses_.empty()) {
    return InvalidArgument("robot_host", "'" + config.robot_host + "' does not resolve");
  }
  auto reverse = net::TcpListener::Bind(config.listen_host, config.reverse_port);
  if (!reverse.ok()) return reverse.error();
  auto trajectory = net::TcpListener::Bind(config.listen_host, config.trajectory_port);
  if (!trajectory.ok()) return trajectory.error();
  auto script_command = net::TcpListener::Bind(config.listen_host, config.script_command_port);
  if (!script_command.ok()) return script_command.error();
  control->reverse_listener_ = std::move(reverse).value();
  control->trajectory_listener_ = std::move(trajectory).value();
  control->script_command_listener_ = std::move(script_command).value();
  control->reverse_port_ = control->reverse_listener_.port();
  control->trajectory_port_ = control->trajectory_listener_.port();
  control->script_command_port_ = control->script_command_listener_.port();
  ExternalControl* self = control.get();
  control->reverse_accept_ =
      std::thread([self] { self->ServePort(Port::kReverse, &self->reverse_listener_); });
  control->trajectory_accept_ =
      std::thread([self] { self->ServePort(Port::kTrajectory, &self->trajectory_listener_); });
  control->script_command_accept_ = std::thread(
      [self] { self->ServePort(Port::kScriptCommand, &self->script_command_listener_); });
  control->keepalive_thread_ = std::thread([self] { self->KeepaliveLoop(); });
  return control;
}

ExternalControl::~ExternalControl() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
    for (auto* stream : {&reverse_, &trajectory_, &script_command_}) {
      if (*stream) (*stream)->Shutdown();
    }
  }
  changed_.notify_all();
  for (std::thread* t :
       {&reverse_accept_, &trajectory_accept_, &script_command_accept_, &keepalive_thread_}) {
    if (t->joinable()) t->join();
  }
}

std::shared_ptr<net::TcpStream>& ExternalControl::StreamFor(Port port) {
  switch (port) {
    case Port::kReverse:
      return reverse_;
    case Port::kTrajectory:
      return trajectory_;
    case Port::kScriptCommand:
      break;
  }
  return script_command_;
}

void ExternalControl::ServePort(Port port, net::TcpListener* listener) {
  std::shared_ptr<net::TcpStream> current;
  std::vector<std::uint8_t> pending;  // partial result bytes (trajectory port)
  auto drop_current = [&] {
    std::lock_guard<std::mutex> lock(mu_);
    if (StreamFor(port) == current) {
      StreamFor(port).reset();
      if (port == Port::kTrajectory) trajectory_link_id_ = 0;
    }
    current.reset();
    pending.clear();
    changed_.notify_all();
  };
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) break;
    }
    // A new connection replaces the current one (the program was restarted).
    Result<net::TcpStream> accepted = listener->Accept(current ? milliseconds(0) : kAcceptPoll);
    std::string peer;
    if (accepted.ok() && !FromRobot(*accepted, &peer)) {
      // Not the robot: it must not take the link over (closed here, on scope exit).
      std::fprintf(stderr,
                   "graspd-bridge: external control: closed a connection to the %s port from %s "
                   "(only the robot %s may connect)\n",
                   PortName(static_cast<int>(port)), peer.c_str(), config_.robot_host.c_str());
      continue;
    }
    if (accepted.ok()) {
      auto stream = std::make_shared<net::TcpStream>(std::move(accepted).value());
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) break;
      if (current) current->Shutdown();
      current = stream;
      StreamFor(port) = stream;
      const std::uint64_t id = next_link_id_++;
      if (port == Port::kTrajectory) {
        trajectory_link_id_ = id;
        result_.reset();
      }
      pending.clear();
      changed_.notify_all();
    }
    if (!current) continue;
    std::uint8_t buffer[256];
    Result<std::size_t> n = current->ReadSome(buffer, sizeof(buffer), kReadPoll);
    if (!n.ok()) {
      if (n.error().code == ErrorCode::kDeadlineExceeded) continue;
      drop_current();
      continue;
    }
    if (port != Port::kTrajectory) continue;  // the robot sends nothing else we use
    pending.insert(pending.end(), buffer, buffer + *n);
    while (pending.size() >= 4) {
      const std::int32_t code = GetInt32(pending.data());
      pending.erase(pending.begin(), pending.begin() + 4);
      std::lock_guard<std::mutex> lock(mu_);
      if (code == static_cast<std::int32_t>(TrajectoryResult::kSuccess) ||
          code == static_cast<std::int32_t>(TrajectoryResult::kCanceled)) {
        result_ = static_cast<TrajectoryResult>(code);
      } else {
        result_ = TrajectoryResult::kFailure;  // FAILURE or anything unknown
      }
      changed_.notify_all();
    }
  }
  if (current) current->Shutdown();
}

bool ExternalControl::FromRobot(const net::TcpStream& stream, std::string* peer) const {
  sockaddr_storage address{};
  socklen_t length = sizeof(address);
  if (::getpeername(stream.fd(), reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    *peer = "an unknown address";
    return false;
  }
  *peer = Numeric(reinterpret_cast<const sockaddr*>(&address));
  return std::find(robot_addresses_.begin(), robot_addresses_.end(), *peer) !=
         robot_addresses_.end();
}

void ExternalControl::KeepaliveLoop() {
  const auto watchdog_ms = static_cast<std::int32_t>(config_.watchdog.count());
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      changed_.wait_for(lock, config_.keepalive_period);
      if (stopping_) return;
    }
    // Under the write lock: a command that changes the mode (SendReverse) is
    // never overtaken by a keepalive carrying the old mode.
    std::lock_guard<std::mutex> write(reverse_write_mu_);
    std::shared_ptr<net::TcpStream> stream;
    ControlMode mode = ControlMode::kIdle;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!keepalive_ || !reverse_) continue;
      stream = reverse_;
      mode = mode_;
    }
    stream->WriteAll(EncodeReverseMessage(MakeModeMessage(mode, watchdog_ms)));
  }
}

MaybeError ExternalControl::SendReverse(const ReverseMessage& message,
                                        std::optional<ControlMode> new_mode) {
  std::lock_guard<std::mutex> write(reverse_write_mu_);
  std::shared_ptr<net::TcpStream> stream;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (new_mode) mode_ = *new_mode;
    stream = reverse_;
  }
  if (!stream) return NotConnected();
  return stream->WriteAll(EncodeReverseMessage(message));
}

MaybeError ExternalControl::WriteTo(Port port, std::span<const std::uint8_t> bytes) {
  std::shared_ptr<net::TcpStream> stream;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stream = StreamFor(port);
  }
  if (!stream) return NotConnected();
  GRASPD_CHECK(port != Port::kReverse);  // the reverse port goes through SendReverse
  std::mutex& write_mu = port == Port::kTrajectory ? trajectory_write_mu_ : script_write_mu_;
  std::lock_guard<std::mutex> lock(write_mu);
  return stream->WriteAll(bytes);
}

bool ExternalControl::ConnectedLocked() const {
  // A socket of an ended program may not have been noticed closed yet by its
  // ServePort thread: check each one's liveness here too.
  for (const auto* stream : {&reverse_, &trajectory_, &script_command_}) {
    if (!*stream || PeerClosed((*stream)->fd())) return false;
  }
  return true;
}

bool ExternalControl::robot_connected() const {
  std::lock_guard<std::mutex> lock(mu_);
  return ConnectedLocked();
}

std::string ExternalControl::ControlScript() const {
  ControlScriptParams params{config_.robot_reachable_host, reverse_port_, trajectory_port_,
                             script_command_port_,
                             static_cast<std::int32_t>(config_.watchdog.count())};
  // Listen validated the host; the ports are bound and the watchdog is > 0.
  return MakeControlScript(params).value();
}

MaybeError ExternalControl::WaitForRobot(milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  if (changed_.wait_for(lock, timeout, [&] { return ConnectedLocked() || stopping_; }) &&
      ConnectedLocked()) {
    return std::nullopt;
  }
  return Error{
      ErrorCode::kDeadlineExceeded, "",
      "the robot program did not connect back within " + std::to_string(timeout.count()) + " ms"};
}

Result<TrajectoryResult> ExternalControl::ExecuteTrajectory(const JointTrajectory& trajectory,
                                                            const std::atomic<bool>& stop,
                                                            milliseconds timeout) {
  Result<std::vector<std::uint8_t>> points = EncodeTrajectory(trajectory);
  if (!points.ok()) return points.error();
  std::lock_guard<std::mutex> execute(execute_mu_);
  const auto deadline = Clock::now() + timeout;
  std::uint64_t link_id = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!ConnectedLocked()) return NotConnected();
    link_id = trajectory_link_id_;
    result_.reset();
  }
  const auto watchdog_ms = static_cast<std::int32_t>(config_.watchdog.count());
  auto restore_idle = [&] {
    std::lock_guard<std::mutex> lock(mu_);
    if (mode_ == ControlMode::kForward) mode_ = ControlMode::kIdle;
  };
  // Points first, then START: the program finds them waiting when it starts reading.
  if (auto e = WriteTo(Port::kTrajectory, *points)) return *e;
  if (auto e = SendReverse(
          MakeTrajectoryControl(TrajectoryAction::kStart,
                                static_cast<std::int32_t>(trajectory.size()), watchdog_ms),
          ControlMode::kForward)) {
    restore_idle();
    return *e;
  }
  bool cancel_sent = false;
  bool timed_out = false;
  Clock::time_point cancel_deadline{};
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    if (result_) {
      const TrajectoryResult result = *result_;
      result_.reset();
      if (mode_ == ControlMode::kForward) mode_ = ControlMode::kIdle;
      lock.unlock();
      if (timed_out) {
        return Error{ErrorCode::kDeadlineExceeded, "",
                     "trajectory did not finish within " + std::to_string(timeout.count()) +
                         " ms (cancelled)"};
      }
      return result;
    }
    if (trajectory_link_id_ != link_id || !ConnectedLocked() || stopping_) {
      if (mode_ == ControlMode::kForward) mode_ = ControlMode::kIdle;
      return ConnectionClosed();
    }
    const auto now = Clock::now();
    if (!cancel_sent && (stop.load() || now >= deadline)) {
      timed_out = !stop.load();
      cancel_sent = true;
      cancel_deadline = now + kCancelGrace;
      lock.unlock();
      SendReverse(MakeTrajectoryControl(TrajectoryAction::kCancel, 0, watchdog_ms), std::nullopt);
      lock.lock();
      continue;
    }
    if (cancel_sent && now >= cancel_deadline) {
      if (mode_ == ControlMode::kForward) mode_ = ControlMode::kIdle;
      if (timed_out) {
        return Error{ErrorCode::kDeadlineExceeded, "",
                     "trajectory did not finish in time and the robot did not confirm the cancel"};
      }
      return Error{ErrorCode::kCancelled, "", "cancelled; the robot did not confirm"};
    }
    changed_.wait_for(lock, kReadPoll);
  }
}

void ExternalControl::StopMotion() {
  SendReverse(
      MakeModeMessage(ControlMode::kStopped, static_cast<std::int32_t>(config_.watchdog.count())),
      ControlMode::kStopped);
  // The program ends on MODE_STOPPED; the next program starts idle.
  std::lock_guard<std::mutex> lock(mu_);
  mode_ = ControlMode::kIdle;
}

void ExternalControl::SetKeepalive(bool on) {
  std::lock_guard<std::mutex> lock(mu_);
  keepalive_ = on;
  changed_.notify_all();
}

MaybeError ExternalControl::SetPayload(double mass_kg, const std::array<double, 3>& cog_m) {
  const std::array<double, 4> values{mass_kg, cog_m[0], cog_m[1], cog_m[2]};
  for (double v : values) {
    if (!std::isfinite(v) || v > 2000 || v < -2000) {
      return InvalidArgument("payload", "mass and centre of gravity must be finite and small");
    }
  }
  const auto bytes = EncodeScriptCommand(ScriptCommand::kSetPayload, values);
  return WriteTo(Port::kScriptCommand, bytes);
}

MaybeError ExternalControl::ZeroForceTorqueSensor() {
  const auto bytes = EncodeScriptCommand(ScriptCommand::kZeroFtSensor, {});
  return WriteTo(Port::kScriptCommand, bytes);
}

}  // namespace graspd::ur
