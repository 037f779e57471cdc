#pragma once
// A simulated OnRobot RG2 / RG6 behind its Compute Box: a libmodbus TCP server
// speaking the register map of robot_bridge/grippers/onrobot_rg_registers.h,
// byte for byte (requests split across TCP segments or merged into one are
// framed by libmodbus from the stream). Behaviour:
//  - only config.unit (65) is served; a request for any other unit gets the
//    exception a Modbus TCP gateway gives for an absent device, 0x0B "gateway
//    target device failed to respond", and changes nothing;
//  - holding registers 0–279 exist (others: exception 0x02 illegal data
//    address); 0–2 (target force, target width, control) are writable, a write
//    that touches a read-only register gets 0x02 and changes nothing;
//  - control = 1 (grip) or 16 (grip with offset) moves the fingers towards the
//    target width at finger_speed_m_s; 8 (stop) holds them where they are;
//    other values are ignored. A target width outside the model's range is
//    clamped to it when the grip starts, and the target force is stored but
//    not modelled (out-of-range forces are accepted and ignored; the driver
//    never sends either);
//  - 267 = actual width (0.1 mm), 275 the same (fingertip offset 0), 268 =
//    status: bit 0 busy while the fingers move, bit 1 grip detected when they
//    stopped on the object (SimulatedFingers) short of the target.
// Clients: up to 8 at once, served by one thread. Thread safety: every public
// method may be called from any thread. The destructor stops and joins.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/grippers/gripper_driver.h"
#include "robot_bridge/grippers/simulated_fingers.h"

namespace graspd {

struct OnRobotRgSimConfig {
  std::string host = "127.0.0.1";  // numeric IPv4 ("0.0.0.0" = all interfaces)
  std::uint16_t port = 502;        // 0 = any free port (see port())
  int unit = 65;
  std::string model = "rg6";  // "rg2" or "rg6"
  double finger_speed_m_s = 0.1;
  double object_width_m = 0.0;  // 0 = nothing between the fingers
};

class OnRobotRgSim {
 public:
  // Errors: INVALID_ARGUMENT naming "model", "finger_speed_m_s", "object_width_m"
  // or "unit"; kInternal naming "port" when it cannot listen.
  static Result<std::unique_ptr<OnRobotRgSim>> Start(const OnRobotRgSimConfig& config);
  ~OnRobotRgSim();
  OnRobotRgSim(const OnRobotRgSim&) = delete;
  OnRobotRgSim& operator=(const OnRobotRgSim&) = delete;

  std::uint16_t port() const { return port_; }
  void SetObjectWidth(double object_width_m);
  double width_m();
  bool busy();
  // Closes every client connection (the fingers keep moving).
  void DropConnections();
  // Modbus requests received so far (any unit, answered or not).
  std::size_t request_count() const { return requests_.load(); }
  std::size_t connections_accepted() const { return accepted_.load(); }

 private:
  struct Modbus;
  OnRobotRgSim(const OnRobotRgSimConfig& config, const GripperRange& range);

  void Serve();
  // Reads and answers one request; false when the connection must close.
  bool HandleRequest(int fd);
  double NowS() const;
  void UpdateReadRegisters();  // requires state_mutex_
  void CloseClient(int fd);

  OnRobotRgSimConfig config_;
  GripperRange range_;
  std::unique_ptr<Modbus> modbus_;
  std::uint16_t port_ = 0;
  int listen_fd_ = -1;
  std::chrono::steady_clock::time_point epoch_;

  std::mutex state_mutex_;
  SimulatedFingers fingers_;

  std::mutex clients_mutex_;
  std::vector<int> clients_;

  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> requests_{0};
  std::atomic<std::size_t> accepted_{0};
  std::thread thread_;
};

}  // namespace graspd
