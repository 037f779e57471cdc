#include "server/robot/robot_registry.h"

#include <cmath>
#include <set>
#include <utility>

namespace graspd::server {
namespace {

bool IsFinitePose(const v1::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) {
    if (!std::isfinite(v)) return false;
  }
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  return std::abs(norm - 1.0) < 1e-3;
}

MaybeError ValidateCell(const v1::CellAnnouncement& cell) {
  if (cell.robot_name().empty()) return InvalidArgument("announce.robot_name", "is empty");
  if (cell.arms().empty()) return InvalidArgument("announce.arms", "a cell needs at least one arm");
  std::set<std::string> names;
  for (int i = 0; i < cell.arms_size(); ++i) {
    const v1::ArmInfo& arm = cell.arms(i);
    const std::string field = "announce.arms[" + std::to_string(i) + "]";
    if (arm.name().empty()) return InvalidArgument(field + ".name", "is empty");
    if (!names.insert(arm.name()).second) {
      return InvalidArgument(field + ".name", "'" + arm.name() + "' is used twice");
    }
    if (!IsFinitePose(arm.base_pose())) {
      return InvalidArgument(field + ".base_pose", "not a finite pose with a unit quaternion");
    }
    const v1::GripperInfo& g = arm.gripper();
    if (!(g.max_width_m() > g.min_width_m()) || !(g.max_force_n() >= g.min_force_n())) {
      return InvalidArgument(field + ".gripper", "width and force ranges must be increasing");
    }
  }
  return std::nullopt;
}

// A job ends at FAILED, PLACED, or LIFTED when it has no place pose.
bool IsTerminal(v1::PickStage stage, bool lift_only) {
  return stage == v1::PICK_STAGE_PLACED || stage == v1::PICK_STAGE_FAILED ||
         (lift_only && stage == v1::PICK_STAGE_LIFTED);
}

}  // namespace

Result<std::uint64_t> RobotRegistry::Attach(const v1::CellAnnouncement& cell,
                                            std::shared_ptr<RobotLink> link) {
  std::lock_guard lock(mu_);
  unannounced_.erase(link.get());  // announced (the stream ends if it is refused)
  if (MaybeError e = ValidateCell(cell)) return *e;
  if (robots_.count(cell.robot_name()) != 0) {
    return Error{ErrorCode::kFailedPrecondition, "announce.robot_name",
                 "robot '" + cell.robot_name() + "' is already attached"};
  }
  if (static_cast<int>(robots_.size()) >= max_robots_) {
    return Error{ErrorCode::kResourceExhausted, "robot.max_robots",
                 "at most " + std::to_string(max_robots_) + " robots may attach"};
  }
  Robot& robot = robots_[cell.robot_name()];
  robot.cell = cell;
  robot.link = std::move(link);
  robot.generation = next_generation_++;
  robot.attached_at = robot.last_message = std::chrono::steady_clock::now();
  return robot.generation;
}

void RobotRegistry::AwaitAnnouncement(const std::shared_ptr<RobotLink>& link,
                                      std::chrono::milliseconds timeout) {
  std::lock_guard lock(mu_);
  unannounced_[link.get()] = {link, std::chrono::steady_clock::now() + timeout, timeout};
}

void RobotRegistry::Detach(const std::string& name, std::uint64_t generation,
                           const std::string& reason) {
  JobListener listener;
  v1::JobProgress failed;
  std::vector<StopDone> stops;
  {
    std::lock_guard lock(mu_);
    auto it = robots_.find(name);
    if (it == robots_.end() || it->second.generation != generation) return;
    if (!it->second.job_id.empty()) {
      listener = std::move(it->second.listener);
      failed.set_job_id(it->second.job_id);
    }
    robots_.erase(it);
    for (auto s = stops_.begin(); s != stops_.end();) {
      if (s->second.robot == name && s->second.generation == generation) {
        stops.push_back(std::move(s->second.done));
        s = stops_.erase(s);
      } else {
        ++s;
      }
    }
  }
  for (StopDone& done : stops) done(false, "the bridge detached before acknowledging: " + reason);
  if (listener) {
    failed.set_stage(v1::PICK_STAGE_FAILED);
    failed.set_message("bridge detached: " + reason);
    listener(failed, true);
  }
}

void RobotRegistry::DetachAll(const std::vector<std::pair<std::string, std::uint64_t>>& robots,
                              const std::string& reason) {
  for (const auto& [name, generation] : robots) Detach(name, generation, reason);
}

void RobotRegistry::NoteMessage(const std::string& name, std::uint64_t generation) {
  std::lock_guard lock(mu_);
  auto it = robots_.find(name);
  if (it != robots_.end() && it->second.generation == generation) {
    it->second.last_message = std::chrono::steady_clock::now();
  }
}

void RobotRegistry::UpdateArmState(const std::string& name, const v1::ArmState& state) {
  std::lock_guard lock(mu_);
  auto it = robots_.find(name);
  if (it != robots_.end()) it->second.arms[state.arm()] = state;
}

void RobotRegistry::ReportProgress(const std::string& name, const v1::JobProgress& progress) {
  JobListener listener;
  bool terminal = false;
  {
    std::lock_guard lock(mu_);
    auto it = robots_.find(name);
    if (it == robots_.end() || it->second.job_id != progress.job_id())
      return;  // stale or cancelled
    terminal = IsTerminal(progress.stage(), it->second.lift_only);
    if (terminal) {
      listener = std::move(it->second.listener);
      it->second.job_id.clear();
    } else {
      listener = it->second.listener;
    }
  }
  if (listener) listener(progress, terminal);
}

Result<v1::CellAnnouncement> RobotRegistry::Cell(const std::string& name) const {
  std::lock_guard lock(mu_);
  auto it = robots_.find(name);
  if (it == robots_.end()) {
    return Error{ErrorCode::kNotFound, "robot", "no robot named '" + name + "' is attached"};
  }
  return it->second.cell;
}

Result<std::string> RobotRegistry::StartJob(const std::string& name, v1::PickJob job,
                                            JobListener listener) {
  std::shared_ptr<RobotLink> link;
  {
    std::lock_guard lock(mu_);
    auto it = robots_.find(name);
    if (it == robots_.end()) {
      return Error{ErrorCode::kNotFound, "robot", "no robot named '" + name + "' is attached"};
    }
    Robot& robot = it->second;
    if (!robot.job_id.empty()) {
      return Error{ErrorCode::kFailedPrecondition, "robot",
                   "robot '" + name + "' is busy with job " + robot.job_id};
    }
    for (const auto& [arm, state] : robot.arms) {
      if (state.status() == v1::ARM_STATUS_PROTECTIVE_STOP ||
          state.status() == v1::ARM_STATUS_EMERGENCY_STOP) {
        return Error{ErrorCode::kFailedPrecondition, "robot",
                     "arm '" + arm + "' is in " + v1::ArmStatus_Name(state.status())};
      }
    }
    robot.job_id = name + "-" + std::to_string(next_job_++);
    robot.listener = std::move(listener);
    robot.lift_only = !job.has_place_pose();
    job.set_job_id(robot.job_id);
    link = robot.link;
  }
  if (before_job_send_) before_job_send_();
  v1::AttachResponse message;
  *message.mutable_job() = job;
  // Dropped only when the stream is ending: its Detach fails the job.
  (void)link->Send(std::move(message));
  return job.job_id();
}

void RobotRegistry::CancelJob(const std::string& name, const std::string& job_id,
                              const std::string& reason) {
  std::shared_ptr<RobotLink> link;
  {
    std::lock_guard lock(mu_);
    auto it = robots_.find(name);
    if (it == robots_.end() || it->second.job_id != job_id) return;
    it->second.job_id.clear();
    it->second.listener = nullptr;
    link = it->second.link;
  }
  v1::AttachResponse message;
  message.mutable_cancel()->set_job_id(job_id);
  message.mutable_cancel()->set_reason(reason);
  (void)link->Send(std::move(message));
}

MaybeError RobotRegistry::EmergencyStop(const std::string& name, const std::string& reason,
                                        std::chrono::milliseconds ack_timeout, StopDone done) {
  std::shared_ptr<RobotLink> link;
  std::uint64_t stop_id = 0;
  {
    std::lock_guard lock(mu_);
    auto it = robots_.find(name);
    if (it == robots_.end()) {
      return Error{ErrorCode::kNotFound, "robot",
                   "no robot named '" + name +
                       "' is attached to this graspd (robot control runs as one replica: "
                       "docs/operations.md)"};
    }
    link = it->second.link;
    stop_id = next_stop_id_++;
    stops_[stop_id] = {name, it->second.generation, std::chrono::steady_clock::now() + ack_timeout,
                       ack_timeout, std::move(done)};
  }
  v1::AttachResponse message;
  message.mutable_emergency_stop()->set_reason(reason);
  message.mutable_emergency_stop()->set_stop_id(stop_id);
  if (!link->Send(std::move(message))) {
    StopDone dropped;
    {
      std::lock_guard lock(mu_);
      auto it = stops_.find(stop_id);
      if (it == stops_.end()) return std::nullopt;  // already answered (detached)
      dropped = std::move(it->second.done);
      stops_.erase(it);
    }
    dropped(false, "the stream to the bridge is ending: the stop could not be sent");
  }
  return std::nullopt;
}

void RobotRegistry::AcknowledgeStop(const std::string& name, std::uint64_t generation,
                                    std::uint64_t stop_id) {
  StopDone done;
  {
    std::lock_guard lock(mu_);
    auto it = stops_.find(stop_id);
    if (it == stops_.end() || it->second.robot != name || it->second.generation != generation) {
      return;
    }
    done = std::move(it->second.done);
    stops_.erase(it);
  }
  done(true, "");
}

std::vector<v1::RobotInfo> RobotRegistry::List() const {
  std::lock_guard lock(mu_);
  std::vector<v1::RobotInfo> out;
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [name, robot] : robots_) {
    v1::RobotInfo& info = out.emplace_back();
    *info.mutable_cell() = robot.cell;
    for (const auto& [arm, state] : robot.arms) *info.add_arms() = state;
    info.set_current_job_id(robot.job_id);
    info.set_attached_s(std::chrono::duration<double>(now - robot.attached_at).count());
  }
  return out;
}

void RobotRegistry::Tick(std::chrono::milliseconds timeout) {
  std::vector<std::shared_ptr<RobotLink>> alive, silent;
  std::vector<std::pair<std::shared_ptr<RobotLink>, std::chrono::milliseconds>> unannounced;
  std::vector<std::pair<std::string, std::uint64_t>> silent_robots;
  std::vector<std::pair<StopDone, std::chrono::milliseconds>> unacknowledged;
  v1::AttachResponse heartbeat;
  {
    std::lock_guard lock(mu_);
    heartbeat.mutable_heartbeat()->set_sequence(++heartbeat_sequence_);
    const auto now = std::chrono::steady_clock::now();
    for (auto& [name, robot] : robots_) {
      if (now - robot.last_message > timeout) {
        silent.push_back(robot.link);
        silent_robots.emplace_back(name, robot.generation);
      } else {
        alive.push_back(robot.link);
      }
    }
    for (auto it = unannounced_.begin(); it != unannounced_.end();) {
      std::shared_ptr<RobotLink> link = it->second.link.lock();
      if (link == nullptr || now >= it->second.deadline) {
        if (link != nullptr) unannounced.emplace_back(std::move(link), it->second.timeout);
        it = unannounced_.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = stops_.begin(); it != stops_.end();) {
      if (now >= it->second.deadline) {
        unacknowledged.emplace_back(std::move(it->second.done), it->second.timeout);
        it = stops_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& link : alive) (void)link->Send(heartbeat);
  const std::string silence =
      "the bridge sent nothing for " + std::to_string(timeout.count()) + " ms";
  for (auto& link : silent) link->Close(ErrorCode::kDeadlineExceeded, silence);
  DetachAll(silent_robots, silence);
  for (auto& [link, waited] : unannounced) {
    link->Close(ErrorCode::kDeadlineExceeded,
                "robot.announce_timeout_ms: the stream announced no cell within " +
                    std::to_string(waited.count()) + " ms");
  }
  for (auto& [done, waited] : unacknowledged) {
    done(false,
         "robot.emergency_stop_ack_timeout_ms: the bridge did not acknowledge the stop "
         "within " +
             std::to_string(waited.count()) + " ms");
  }
}

void RobotRegistry::CloseAll(const std::string& reason) {
  std::vector<std::shared_ptr<RobotLink>> links;
  std::vector<std::pair<std::string, std::uint64_t>> robots;
  {
    std::lock_guard lock(mu_);
    for (auto& [name, robot] : robots_) {
      links.push_back(robot.link);
      robots.emplace_back(name, robot.generation);
    }
  }
  for (auto& link : links) link->Close(ErrorCode::kFailedPrecondition, reason);
  DetachAll(robots, reason);
}

std::size_t RobotRegistry::size() const {
  std::lock_guard lock(mu_);
  return robots_.size();
}

}  // namespace graspd::server
