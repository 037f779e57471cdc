#pragma once
// The robots whose bridges are attached (RobotService): each robot's cell,
// latest arm states, its link back to the bridge (the Attach stream's write
// side) and its one running job with the Pick call that listens to it.
// Thread-safe: every method locks; links, listeners and stop callbacks are
// called outside the lock, so they may call back into the registry. Callers
// must not hold a lock of their own that a listener takes (PickReactor's).

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"
#include "graspd/v1/robot_service.pb.h"

namespace graspd::server {

// The bridge end of one Attach stream.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  // Queues a message to the bridge; false when dropped (the stream is ending).
  virtual bool Send(v1::AttachResponse message) = 0;
  // Ends the stream with an error (e.g. the bridge went silent). Calls nothing
  // outside the stream: the registry detaches the robot itself.
  virtual void Close(ErrorCode code, const std::string& message) = 0;
};

// Receives the running job's progress; `terminal` on its last call.
using JobListener = std::function<void(const v1::JobProgress& progress, bool terminal)>;
// The outcome of an emergency stop: delivered = the bridge acknowledged it;
// otherwise `reason` says why not.
using StopDone = std::function<void(bool delivered, const std::string& reason)>;

class RobotRegistry {
 public:
  // `before_job_send` (tests only): ServiceHooks::before_job_send.
  explicit RobotRegistry(int max_robots, std::function<void()> before_job_send = {})
      : max_robots_(max_robots), before_job_send_(std::move(before_job_send)) {}

  // INVALID_ARGUMENT naming "announce.<field>" for a bad cell;
  // kFailedPrecondition naming "announce.robot_name" when the name is already
  // attached (the service answers ALREADY_EXISTS); RESOURCE_EXHAUSTED over
  // max_robots. Returns the attachment's generation.
  Result<std::uint64_t> Attach(const v1::CellAnnouncement& cell, std::shared_ptr<RobotLink> link);
  // A stream that has not announced yet: Tick closes it (DEADLINE_EXCEEDED,
  // naming robot.announce_timeout_ms) once `timeout` passed without Attach.
  void AwaitAnnouncement(const std::shared_ptr<RobotLink>& link, std::chrono::milliseconds timeout);
  // The robot's running job ends FAILED with `reason`. A stale generation is ignored.
  void Detach(const std::string& robot, std::uint64_t generation, const std::string& reason);

  // From the bridge.
  void NoteMessage(const std::string& robot, std::uint64_t generation);
  void UpdateArmState(const std::string& robot, const v1::ArmState& state);
  void ReportProgress(const std::string& robot, const v1::JobProgress& progress);

  // NOT_FOUND for an unknown robot.
  Result<v1::CellAnnouncement> Cell(const std::string& robot) const;
  // Sends `job` (its job_id is assigned here and returned) to the robot's
  // bridge. NOT_FOUND unknown robot; FAILED_PRECONDITION when it runs a job or
  // an arm is in a protective or emergency stop.
  Result<std::string> StartJob(const std::string& robot, v1::PickJob job, JobListener listener);
  // Asks the bridge to stop the job; its listener is not called again.
  void CancelJob(const std::string& robot, const std::string& job_id, const std::string& reason);
  // Sends the stop; NOT_FOUND for a robot not attached here. Otherwise `done`
  // runs exactly once: delivered when the bridge acknowledges it
  // (AcknowledgeStop); not delivered when the message could not be queued,
  // the bridge detaches first, or `ack_timeout` passes (checked on Tick).
  MaybeError EmergencyStop(const std::string& robot, const std::string& reason,
                           std::chrono::milliseconds ack_timeout, StopDone done);
  // From the bridge: it stopped every arm for `stop_id`. Stale ids are ignored.
  void AcknowledgeStop(const std::string& robot, std::uint64_t generation, std::uint64_t stop_id);

  std::vector<v1::RobotInfo> List() const;
  // Heartbeats to every bridge; bridges silent longer than `timeout` are
  // closed and detached; unannounced streams and unacknowledged stops past
  // their time end.
  void Tick(std::chrono::milliseconds timeout);
  // Ends every Attach stream and detaches its robot (server shutdown).
  void CloseAll(const std::string& reason);
  std::size_t size() const;

 private:
  struct Robot {
    v1::CellAnnouncement cell;
    std::shared_ptr<RobotLink> link;
    std::uint64_t generation = 0;
    std::map<std::string, v1::ArmState> arms;
    std::chrono::steady_clock::time_point attached_at;
    std::chrono::steady_clock::time_point last_message;
    std::string job_id;
    bool lift_only = false;
    JobListener listener;
  };

  struct PendingStop {
    std::string robot;
    std::uint64_t generation = 0;
    std::chrono::steady_clock::time_point deadline;
    std::chrono::milliseconds timeout{0};
    StopDone done;
  };
  struct PendingAnnouncement {
    std::weak_ptr<RobotLink> link;
    std::chrono::steady_clock::time_point deadline;
    std::chrono::milliseconds timeout{0};
  };
  // Detaches every robot in `robots` (name, generation) with `reason`.
  void DetachAll(const std::vector<std::pair<std::string, std::uint64_t>>& robots,
                 const std::string& reason);

  const int max_robots_;
  const std::function<void()> before_job_send_;
  mutable std::mutex mu_;
  std::map<std::string, Robot> robots_;
  std::uint64_t next_generation_ = 1;
  std::uint64_t next_job_ = 1;
  std::uint64_t heartbeat_sequence_ = 0;
  std::map<std::uint64_t, PendingStop> stops_;  // by stop_id
  std::uint64_t next_stop_id_ = 1;
  std::map<const RobotLink*, PendingAnnouncement> unannounced_;
};

}  // namespace graspd::server
