#pragma once
// The bridge side of Universal Robots "external control" (docs/architecture.md, robot_bridge/): the
// bridge listens on three ports, sends ControlScript() to the controller's
// primary/secondary interface, and the robot program connects back:
//   reverse (50001)        bridge → robot, every keepalive_period: the control
//                          mode message (external_control_protocol.h); the
//                          program's read timeout on it is the watchdog,
//   trajectory (50003)     bridge → robot: trajectory points; robot → bridge:
//                          one result per trajectory,
//   script command (50004) bridge → robot: payload / tool voltage commands.
// Only the robot may connect: a connection from any address that robot_host
// does not resolve to is closed at once and logged (stderr), and the robot's
// current connection stays.
// When the watchdog lapses (graspd silent, SetKeepalive(false), network gone)
// the program runs stopj, halts and closes its sockets; so does MODE_STOPPED
// (StopMotion). To move again, send ControlScript() again and WaitForRobot.
//
// Errors: kFailedPrecondition "robot program not connected" / "connection
// closed", kDeadlineExceeded (WaitForRobot, ExecuteTrajectory), kInvalidArgument
// for a trajectory that cannot be encoded (NaN, times not increasing, empty).
// Thread safety: every method may be called from any thread; one
// ExecuteTrajectory runs at a time (a second waits for the first).
// Ownership: owns its listeners, connections and threads; the destructor stops
// them (the robot program then sees its sockets close and stops).

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/motion/joint_trajectory.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/ur/external_control/external_control_protocol.h"

namespace graspd::ur {

struct ExternalControlConfig {
  std::string listen_host = "127.0.0.1";
  // The address the robot program connects back to (this machine as the robot sees it).
  std::string robot_reachable_host = "127.0.0.1";
  // The robot controller (numeric or a name, resolved once by Listen): the
  // only peer the three ports accept.
  std::string robot_host = "127.0.0.1";
  // 0 = ephemeral (tests); read the bound ports back from the accessors.
  std::uint16_t reverse_port = 50001;
  std::uint16_t trajectory_port = 50003;
  std::uint16_t script_command_port = 50004;
  // The robot program's read timeout on the reverse socket. Must be > 0
  // (GRASPD_CHECK): on the robot a timeout of 0 means "wait forever".
  std::chrono::milliseconds watchdog{100};
  // How often the keepalive thread sends the current mode; must be < watchdog.
  std::chrono::milliseconds keepalive_period{20};
};

class ExternalControl {
 public:
  // Binds the three ports and starts the accept and keepalive threads.
  // kInternal naming the address when a port is taken; kInvalidArgument
  // "robot_host" when it does not resolve.
  static Result<std::unique_ptr<ExternalControl>> Listen(const ExternalControlConfig& config);
  ~ExternalControl();
  ExternalControl(const ExternalControl&) = delete;
  ExternalControl& operator=(const ExternalControl&) = delete;

  std::uint16_t reverse_port() const { return reverse_port_; }
  std::uint16_t trajectory_port() const { return trajectory_port_; }
  std::uint16_t script_command_port() const { return script_command_port_; }
  const ExternalControlConfig& config() const { return config_; }

  // Our URScript program with robot_reachable_host, the bound ports and the
  // watchdog filled in (control_script.h).
  std::string ControlScript() const;

  // Blocks until the program is connected on all three ports.
  MaybeError WaitForRobot(std::chrono::milliseconds timeout);
  bool robot_connected() const;

  // Sends the points over the trajectory port and TRAJECTORY_START over the
  // reverse port, then blocks until the robot reports the result. `stop` set →
  // TRAJECTORY_CANCEL; the robot's answer (kCanceled) is returned, or kCancelled
  // when it gives none within a second. `timeout` passed → cancelled and
  // kDeadlineExceeded. kFailedPrecondition "connection closed" when the program
  // disconnects meanwhile (its watchdog lapsed, it was stopped).
  Result<TrajectoryResult> ExecuteTrajectory(const JointTrajectory& trajectory,
                                             const std::atomic<bool>& stop,
                                             std::chrono::milliseconds timeout);

  // MODE_STOPPED now: the program stops the arm (stopj) and ends; a running
  // ExecuteTrajectory returns "connection closed".
  void StopMotion();

  // While off ("held") the keepalive thread sends nothing, so the program's
  // watchdog lapses and it stops. On by default.
  void SetKeepalive(bool on);

  // Script-command interface (fire and forget; kFailedPrecondition when not connected).
  MaybeError SetPayload(double mass_kg, const std::array<double, 3>& cog_m);
  MaybeError ZeroForceTorqueSensor();

 private:
  enum class Port { kReverse, kTrajectory, kScriptCommand };

  explicit ExternalControl(const ExternalControlConfig& config);
  // One thread per port: accepts (a new connection replaces the old one) and
  // reads the current connection, noticing when it closes.
  void ServePort(Port port, net::TcpListener* listener);
  void KeepaliveLoop();
  // Sends one reverse message, first setting the mode the keepalive repeats
  // (when given), both under reverse_write_mu_.
  MaybeError SendReverse(const ReverseMessage& message, std::optional<ControlMode> new_mode);
  MaybeError WriteTo(Port port, std::span<const std::uint8_t> bytes);
  std::shared_ptr<net::TcpStream>& StreamFor(Port port);
  bool ConnectedLocked() const;

  // Whether `stream`'s peer is one of robot_addresses_.
  bool FromRobot(const net::TcpStream& stream, std::string* peer) const;

  const ExternalControlConfig config_;
  std::vector<std::string> robot_addresses_;  // numeric, from robot_host
  std::uint16_t reverse_port_ = 0, trajectory_port_ = 0, script_command_port_ = 0;
  net::TcpListener reverse_listener_, trajectory_listener_, script_command_listener_;

  mutable std::mutex mu_;
  std::condition_variable changed_;
  std::shared_ptr<net::TcpStream> reverse_, trajectory_, script_command_;
  std::uint64_t trajectory_link_id_ = 0;  // which connection results belong to
  std::uint64_t next_link_id_ = 1;
  std::optional<TrajectoryResult> result_;  // from the current trajectory connection
  ControlMode mode_ = ControlMode::kIdle;   // what the keepalive sends
  bool keepalive_ = true;
  bool stopping_ = false;

  std::mutex reverse_write_mu_;  // keepalive and commands interleave whole messages
  std::mutex script_write_mu_;
  std::mutex trajectory_write_mu_;
  std::mutex execute_mu_;  // one trajectory at a time

  std::thread reverse_accept_, trajectory_accept_, script_command_accept_, keepalive_thread_;
};

}  // namespace graspd::ur
