#pragma once
// A simulated Robotiq 2F-85 / 2F-140 behind the Robotiq URCap's socket server
// (robot_bridge/grippers/robotiq_2f_protocol.h), byte for byte: requests are
// lines (split across TCP segments or several in one are framed from the
// stream), "SET VAR n [VAR n ...]" answers "ack" (no terminator), "GET VAR"
// answers "VAR n\n". Behaviour:
//  - STA goes 0 → 1 → 3 activation_time_s after ACT rises to 1; ACT 0 resets
//    (STA 0, fingers stop). GTO 1 before activation completes sets FLT 5 and
//    moves nothing;
//  - while active with GTO 1, each POS request (and GTO rising) starts a motion
//    to that position (PRE echoes it); GTO 0 stops the fingers where they are;
//  - POS n maps onto the stroke (0 = open); speed = finger_speed_m_s ·
//    (SPE + 1) / 256 (SPE and FOR start at 255); FOR is stored, not modelled;
//  - OBJ: 0 moving, 1 / 2 stopped on the object opening / closing, 3 otherwise;
//  - readable: ACT GTO POS PRE SPE FOR STA OBJ FLT; writable: ACT GTO POS SPE
//    FOR ATR ARD;
//  - anything else (unknown command or variable, a value that is not an
//    integer 0–255, a SET without pairs) is answered "?\n" and changes nothing
//    (the sim's choice: the URCap's answer to malformed requests is not
//    documented); empty lines are ignored; a line over 1024 bytes closes the
//    connection.
// One thread per client. Thread safety: every public method may be called
// from any thread. The destructor stops and joins.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/grippers/simulated_fingers.h"
#include "robot_bridge/net/tcp_socket.h"

namespace graspd {

struct Robotiq2fSimConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 63352;  // 0 = any free port (see port())
  std::string model = "2f85";  // "2f85" or "2f140"
  double finger_speed_m_s = 0.15;
  double object_width_m = 0.0;  // 0 = nothing between the fingers
  double activation_time_s = 0.2;
};

class Robotiq2fSim {
 public:
  // Errors: INVALID_ARGUMENT naming "model", "finger_speed_m_s",
  // "object_width_m" or "activation_time_s"; the listener's errors (tcp_socket.h).
  static Result<std::unique_ptr<Robotiq2fSim>> Start(const Robotiq2fSimConfig& config);
  ~Robotiq2fSim();
  Robotiq2fSim(const Robotiq2fSim&) = delete;
  Robotiq2fSim& operator=(const Robotiq2fSim&) = delete;

  std::uint16_t port() const { return listener_.port(); }
  void SetObjectWidth(double object_width_m);
  double width_m();
  // Closes every client connection (the fingers keep moving).
  void DropConnections();
  // Request lines received so far (answered or not).
  std::size_t request_count() const { return requests_.load(); }
  std::size_t connections_accepted() const { return accepted_.load(); }
  // The reply to one request line without its newline ("" = none), as a
  // connection is answered (fuzz/robotiq_sim_fuzzer.cc feeds it directly).
  std::string Answer(const std::string& line);

 private:
  struct Session {
    std::thread thread;
    std::shared_ptr<net::TcpStream> stream;
    std::shared_ptr<std::atomic<bool>> done;
  };

  Robotiq2fSim(const Robotiq2fSimConfig& config, net::TcpListener listener, double stroke_m);
  void AcceptLoop();
  void Serve(net::TcpStream& stream);
  std::string Set(const std::vector<std::string>& words);
  std::string Get(const std::string& variable);
  void Update();  // requires mutex_
  double NowS() const;

  Robotiq2fSimConfig config_;
  net::TcpListener listener_;
  double stroke_m_;
  std::chrono::steady_clock::time_point epoch_;

  std::mutex mutex_;  // the gripper's registers and fingers
  SimulatedFingers fingers_;
  int act_ = 0, gto_ = 0, pos_request_ = 0, pre_ = 0, spe_ = 255, for_ = 255, atr_ = 0, ard_ = 0;
  int sta_ = 0, flt_ = 0;
  double activation_started_s_ = 0.0;

  std::mutex sessions_mutex_;
  std::vector<Session> sessions_;

  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> requests_{0};
  std::atomic<std::size_t> accepted_{0};
  std::thread accept_thread_;
};

}  // namespace graspd
