#pragma once
// graspd-bridge's link to graspd: opens RobotService.Attach, announces the
// cell, then sends heartbeats and arm states and runs the jobs it receives one
// at a time (pick_job_runner.h), streaming their progress. Reconnects with a
// back-off when the stream ends. `link` (graspd_link.h): TLS credentials and
// the bridge token sent on every Attach; default = plaintext, no token.
// Safety: when graspd goes silent (no message for the heartbeat timeout it
// announced) or the stream breaks, every arm is stopped and held, the running
// job ends FAILED ("graspd went silent"), and the bridge reconnects; an
// emergency stop stops every arm at once, ends the job, is acknowledged to
// graspd (EmergencyStopAck) and refuses new jobs until the bridge restarts
// (latched). Silence is watched on a thread that never writes, so a write
// blocked on a stalled stream cannot hide it. A job that arrives once Stop()
// was called or the stream is ending is refused, never started. Thread-safe:
// Run on one thread, status() and Stop() from any.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "robot_bridge/bridge/bridge_arm.h"
#include "robot_bridge/bridge/cell/cell_config.h"
#include "robot_bridge/bridge/graspd_link.h"

namespace graspd::bridge {

struct BridgeStatus {
  bool attached = false;
  int attach_count = 0;  // successful Attach streams so far
  int jobs_started = 0;
  int jobs_succeeded = 0;
  int holds = 0;  // times the arms were held because graspd went silent / the link broke
  bool emergency_stopped = false;
  std::string last_event;  // the latest thing worth telling an operator
};

// Test-only seams (tests/robot_bridge/bridge/bridge_session_test.cc forces
// interleavings with them); production leaves them empty.
struct BridgeSessionHooks {
  // On the thread reading from graspd: a job arrived and is about to start.
  std::function<void()> before_job_start;
  // Before each message to graspd is written, on the writing thread.
  std::function<void()> before_write;
};

class BridgeSession {
 public:
  BridgeSession(CellConfig cell, std::vector<std::unique_ptr<BridgeArm>> arms, GraspdLink link = {},
                BridgeSessionHooks hooks = {});
  ~BridgeSession();

  // Attach / serve / reconnect until Stop().
  void Run();
  void Stop();
  BridgeStatus status() const;
  const std::vector<std::unique_ptr<BridgeArm>>& arms() const { return arms_; }

 private:
  struct Stream;
  void ServeOnce();
  void Note(const std::string& event);
  void HoldArms(const std::string& why);
  void StartJob(Stream& stream, const v1::PickJob& job);
  void FinishJob();
  v1::CellAnnouncement Announcement() const;
  std::vector<v1::ArmState> ArmStates();

  const CellConfig cell_;
  std::vector<std::unique_ptr<BridgeArm>> arms_;
  std::shared_ptr<grpc::ChannelCredentials> credentials_;
  grpc::ChannelArguments channel_args_;
  std::string token_;  // sent on every Attach; never logged
  const BridgeSessionHooks hooks_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mu_;
  BridgeStatus status_;
  std::thread job_thread_;
  // Set (under mu_) by Stop, holds and a stream's end; reset only by StartJob
  // under mu_ after checking stop_ and the stream, so a stop is never undone.
  std::atomic<bool> job_stop_{false};
  std::atomic<bool> job_running_{false};
  std::string job_id_;
  Stream* current_ = nullptr;  // guarded by mu_
};

}  // namespace graspd::bridge
