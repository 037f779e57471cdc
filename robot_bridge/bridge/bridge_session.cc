#include "robot_bridge/bridge/bridge_session.h"

#include <utility>

#include "proto/convert/pose_conversion.h"
#include "robot_bridge/bridge/pick_job_runner.h"

namespace graspd::bridge {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::int64_t NowMs() {
  return std::chrono::duration_cast<milliseconds>(Clock::now().time_since_epoch()).count();
}

// auto_enable: the bridge powers the arm on for a job, so a powered-off arm is still ready.
v1::ArmStatus StatusOf(const ArmState& state, bool auto_enable) {
  switch (state.safety) {
    case ArmSafety::kNormal:
    case ArmSafety::kReduced:
      return state.enabled || auto_enable ? v1::ARM_STATUS_READY : v1::ARM_STATUS_NOT_ENABLED;
    case ArmSafety::kProtectiveStop:
      return v1::ARM_STATUS_PROTECTIVE_STOP;
    case ArmSafety::kEmergencyStop:
      return v1::ARM_STATUS_EMERGENCY_STOP;
    case ArmSafety::kOther:
      return v1::ARM_STATUS_PROTECTIVE_STOP;
  }
  return v1::ARM_STATUS_PROTECTIVE_STOP;
}

}  // namespace

struct BridgeSession::Stream {
  grpc::ClientContext context;
  std::unique_ptr<grpc::ClientReaderWriter<v1::AttachRequest, v1::AttachResponse>> rw;
  std::mutex write_mu;
  std::atomic<std::int64_t> last_server_ms{NowMs()};
  std::atomic<int> server_timeout_ms{1000};
  std::atomic<bool> broken{false};
  bool ending = false;  // guarded by BridgeSession::mu_: no job starts once set
  const BridgeSessionHooks* hooks = nullptr;

  bool Write(const v1::AttachRequest& message) {
    std::lock_guard lock(write_mu);
    if (broken.load()) return false;
    if (hooks->before_write) hooks->before_write();
    if (!rw->Write(message)) broken = true;
    return !broken.load();
  }
};

BridgeSession::BridgeSession(CellConfig cell, std::vector<std::unique_ptr<BridgeArm>> arms,
                             GraspdLink link, BridgeSessionHooks hooks)
    : cell_(std::move(cell)),
      arms_(std::move(arms)),
      credentials_(std::move(link.credentials)),
      channel_args_(LinkChannelArguments(link)),
      token_(std::move(link.token)),
      hooks_(std::move(hooks)) {
  if (!credentials_) credentials_ = grpc::InsecureChannelCredentials();
}

BridgeSession::~BridgeSession() {
  Stop();
  if (job_thread_.joinable()) job_thread_.join();
}

void BridgeSession::Stop() {
  std::lock_guard lock(mu_);
  stop_ = true;
  job_stop_ = true;
  if (current_ != nullptr) current_->context.TryCancel();
}

BridgeStatus BridgeSession::status() const {
  std::lock_guard lock(mu_);
  return status_;
}

void BridgeSession::Note(const std::string& event) {
  std::lock_guard lock(mu_);
  status_.last_event = event;
}

void BridgeSession::HoldArms(const std::string& why) {
  {
    std::lock_guard lock(mu_);
    job_stop_ = true;
  }
  for (auto& arm : arms_) arm->arm->Stop();
  std::lock_guard lock(mu_);
  ++status_.holds;
  status_.last_event = "arms held: " + why;
}

void BridgeSession::Run() {
  while (!stop_.load()) {
    ServeOnce();
    const auto until = Clock::now() + milliseconds(cell_.reconnect_backoff_ms);
    while (!stop_.load() && Clock::now() < until) std::this_thread::sleep_for(milliseconds(20));
  }
}

v1::CellAnnouncement BridgeSession::Announcement() const {
  v1::CellAnnouncement cell;
  cell.set_robot_name(cell_.robot_name);
  cell.set_frame_id(cell_.frame_id);
  cell.set_table_height_m(cell_.table_height_m);
  cell.set_bridge_version("graspd-bridge 0.1.0");
  for (const auto& bridge_arm : arms_) {
    const ArmCellConfig& a = bridge_arm->config;
    v1::ArmInfo& info = *cell.add_arms();
    info.set_name(a.name);
    info.set_model(a.model);
    ToProtoPose(a.X_WBase, *info.mutable_base_pose());
    info.set_controller_address(a.controller_host);
    const GripperRange& range = bridge_arm->gripper->range();
    v1::GripperInfo& g = *info.mutable_gripper();
    g.set_type(bridge_arm->gripper->type());
    g.set_min_width_m(range.min_width_m);
    g.set_max_width_m(range.max_width_m);
    g.set_min_force_n(range.min_force_n);
    g.set_max_force_n(range.max_force_n);
    g.set_tcp_offset_m(a.tcp_offset_m);
    v1::AxisAlignedBox& w = *info.mutable_workspace();
    w.set_frame_id(cell_.frame_id);
    ToProtoVector(a.workspace_W.min_m, *w.mutable_min_m());
    ToProtoVector(a.workspace_W.max_m, *w.mutable_max_m());
  }
  return cell;
}

std::vector<v1::ArmState> BridgeSession::ArmStates() {
  std::vector<v1::ArmState> states;
  bool estop = false;
  {
    std::lock_guard lock(mu_);
    estop = status_.emergency_stopped;
  }
  for (auto& bridge_arm : arms_) {
    v1::ArmState& s = states.emplace_back();
    s.set_arm(bridge_arm->config.name);
    Result<ArmState> state = bridge_arm->arm->State();
    if (!state.ok()) {
      s.set_status(v1::ARM_STATUS_DISCONNECTED);
      continue;
    }
    for (double q : state->actual_q) s.add_joint_positions_rad(q);
    ToProtoPose(ToolPoseInWorld(bridge_arm->safety, state->actual_q), *s.mutable_tool_pose());
    s.set_robot_mode(state->robot_mode);
    s.set_safety_mode(state->safety_mode);
    v1::ArmStatus status = StatusOf(*state, bridge_arm->config.auto_enable);
    if (status == v1::ARM_STATUS_READY && job_running_.load()) status = v1::ARM_STATUS_BUSY;
    if (estop) status = v1::ARM_STATUS_EMERGENCY_STOP;
    s.set_status(status);
  }
  return states;
}

void BridgeSession::StartJob(Stream& stream, const v1::PickJob& job) {
  auto refuse = [&](const std::string& why) {
    v1::AttachRequest message;
    v1::JobProgress& p = *message.mutable_progress();
    p.set_job_id(job.job_id());
    p.set_stage(v1::PICK_STAGE_FAILED);
    p.set_message(why);
    stream.Write(message);
  };
  {
    std::lock_guard lock(mu_);
    if (status_.emergency_stopped) return refuse("emergency stop latched: restart the bridge");
  }
  if (job_running_.load()) return refuse("the bridge is running job " + job_id_);
  if (job_thread_.joinable()) job_thread_.join();
  if (hooks_.before_job_start) hooks_.before_job_start();
  bool ending = false;
  {
    // Checked and reset together under mu_, where Stop() and the stream's end
    // set them: a stop that came first is never undone.
    std::lock_guard lock(mu_);
    ending = stop_.load() || stream.ending;
    if (ending) {
      status_.last_event = "job " + job.job_id() + " refused: the link to graspd is ending";
    } else {
      job_stop_ = false;
      job_running_ = true;
      job_id_ = job.job_id();
      ++status_.jobs_started;
      status_.last_event = "job " + job.job_id() + " started";
    }
  }
  if (ending) return refuse("the bridge is stopping or its link to graspd is ending");
  job_thread_ = std::thread([this, &stream, job] {
    std::vector<BridgeArm*> arms;
    for (auto& a : arms_) arms.push_back(a.get());
    bool succeeded = false;
    std::string last;
    RunPickJob(
        job, arms, cell_,
        [&](const v1::JobProgress& progress) {
          v1::AttachRequest message;
          *message.mutable_progress() = progress;
          succeeded = progress.stage() != v1::PICK_STAGE_FAILED;
          last = v1::PickStage_Name(progress.stage()) +
                 (progress.message().empty() ? "" : ": " + progress.message());
          stream.Write(message);
        },
        job_stop_);
    {
      std::lock_guard lock(mu_);
      if (succeeded) ++status_.jobs_succeeded;
      status_.last_event = "job " + job.job_id() + " ended " + last;
    }
    job_running_ = false;
  });
}

void BridgeSession::ServeOnce() {
  auto channel = grpc::CreateCustomChannel(cell_.graspd_address, credentials_, channel_args_);
  auto stub = v1::RobotService::NewStub(channel);
  Stream stream;
  stream.hooks = &hooks_;
  if (!token_.empty()) stream.context.AddMetadata("authorization", "Bearer " + token_);
  stream.rw = stub->Attach(&stream.context);
  {
    std::lock_guard lock(mu_);
    current_ = &stream;
    if (stop_.load()) stream.context.TryCancel();
  }
  v1::AttachRequest announce;
  *announce.mutable_announce() = Announcement();
  stream.Write(announce);

  std::thread reader([&] {
    v1::AttachResponse message;
    while (stream.rw->Read(&message)) {
      stream.last_server_ms = NowMs();
      switch (message.message_case()) {
        case v1::AttachResponse::kAttached: {
          // Bounded by the cell (max_heartbeat_timeout_ms): graspd cannot make
          // the bridge wait out a longer silence before it holds the arms.
          bool clamped = false;
          stream.server_timeout_ms = EffectiveHeartbeatTimeoutMs(
              cell_, message.attached().heartbeat_timeout_ms(), &clamped);
          std::lock_guard lock(mu_);
          status_.attached = true;
          ++status_.attach_count;
          status_.last_event =
              "attached as " + message.attached().robot_name() +
              (clamped ? " (graspd's heartbeat timeout " +
                             std::to_string(message.attached().heartbeat_timeout_ms()) +
                             " ms clamped to the cell's max_heartbeat_timeout_ms " +
                             std::to_string(cell_.max_heartbeat_timeout_ms) + " ms)"
                       : "");
          break;
        }
        case v1::AttachResponse::kJob:
          StartJob(stream, message.job());
          break;
        case v1::AttachResponse::kCancel:
          if (message.cancel().job_id() == job_id_) job_stop_ = true;
          break;
        case v1::AttachResponse::kEmergencyStop: {
          {
            std::lock_guard lock(mu_);
            status_.emergency_stopped = true;
          }
          HoldArms("emergency stop: " + message.emergency_stop().reason());
          // The arms are stopped: tell graspd (servers that expect no ack send stop_id 0).
          if (message.emergency_stop().stop_id() != 0) {
            v1::AttachRequest ack;
            ack.mutable_emergency_stop_ack()->set_stop_id(message.emergency_stop().stop_id());
            stream.Write(ack);
          }
          break;
        }
        default:
          break;
      }
    }
    stream.broken = true;
  });

  // Heartbeats and arm states on their own thread: a write can block (graspd
  // not reading), and the silence watch below must go on meanwhile.
  std::atomic<bool> writer_done{false};
  std::thread writer([&] {
    std::int64_t last_state_ms = 0;
    while (!writer_done.load() && !stream.broken.load()) {
      std::this_thread::sleep_for(milliseconds(std::min(cell_.heartbeat_period_ms, 50)));
      const std::int64_t now = NowMs();
      v1::AttachRequest heartbeat;
      heartbeat.mutable_heartbeat()->set_sequence(static_cast<std::uint64_t>(now));
      stream.Write(heartbeat);
      if (now - last_state_ms >= cell_.state_period_ms) {
        last_state_ms = now;
        for (v1::ArmState& state : ArmStates()) {
          v1::AttachRequest message;
          *message.mutable_arm_state() = std::move(state);
          stream.Write(message);
        }
      }
    }
  });

  std::string ended_because = "the link to graspd broke";
  while (!stop_.load() && !stream.broken.load()) {
    std::this_thread::sleep_for(milliseconds(10));
    const std::int64_t now = NowMs();
    const int timeout = std::max(stream.server_timeout_ms.load(), 2 * cell_.heartbeat_period_ms);
    if (now - stream.last_server_ms.load() > timeout) {
      ended_because =
          "graspd went silent for " + std::to_string(now - stream.last_server_ms.load()) + " ms";
      break;
    }
  }
  {
    // From here no job starts (StartJob checks `ending` under mu_).
    std::lock_guard lock(mu_);
    stream.ending = true;
    job_stop_ = true;
  }
  if (!stop_.load()) {
    // The arms must not go on without graspd: hold them and end the job.
    if (job_running_.load()) HoldArms(ended_because);
    Note(ended_because);
  }
  // Unblocks a blocked write and the reader.
  stream.context.TryCancel();
  writer_done = true;
  writer.join();
  reader.join();
  if (job_thread_.joinable()) job_thread_.join();
  (void)stream.rw->Finish();  // cancelled: releases the call
  {
    std::lock_guard lock(mu_);
    current_ = nullptr;
    status_.attached = false;
  }
}

}  // namespace graspd::bridge
