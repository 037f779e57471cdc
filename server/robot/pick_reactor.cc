#include "server/robot/pick_reactor.h"

#include <cmath>

#include "proto/convert/pose_conversion.h"
#include "server/calls/request_id.h"
#include "server/conversion/plan_response_conversion.h"
#include "server/conversion/status_mapping.h"
#include "server/planning/plan_pipelines.h"
#include "server/security/client_identity.h"
#include "server/security/robot_access.h"
#include "server/security/robot_audit.h"

namespace graspd::server {
PickReactor::PickReactor(ServiceContext& service, RobotRegistry& registry,
                         grpc::CallbackServerContext* context, const v1::PickRequest* request)
    : service_(service),
      registry_(registry),
      context_(context),
      request_(request),
      log_(service.logger, "/graspd.v1.RobotService/Pick", RequestIdFor(*context), context->peer()),
      writer_(this),
      job_state_(std::make_shared<JobState>()) {
  job_state_->reactor = this;
  context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
  log_.Add({"robot", request_->robot()});
  // Security (server/security): the token's robots; End writes the audit line.
  if (grpc::Status access = CheckRobotAccess(*context_, request_->robot()); !access.ok()) {
    End(access);
    return;
  }
  Result<AdmissionTicket> ticket = service_.AdmitSession(*context_, "Pick", nullptr);
  if (!ticket.ok()) {
    End(ToGrpcStatus(ticket.error()));
    return;
  }
  ticket_ = std::move(ticket).value();
  if (MaybeError e = Validate()) {
    End(ToGrpcStatus(*e));
    return;
  }
  job_state_->planning = true;
  ++refs_;
  if (!service_.pool.TrySubmit([this] {
        PlanOnWorker();
        Unref();
      })) {
    job_state_->planning = false;
    --refs_;
    End(grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        "planning queue full (capacity " + std::to_string(service_.pool.queue_capacity()) + ")"));
  }
}

MaybeError PickReactor::Validate() {
  if (request_->robot().empty()) return InvalidArgument("robot", "is empty");
  if (!request_->has_plan()) return InvalidArgument("plan", "a scene to plan on is required");
  const double speed = request_->speed_scale();
  if (!std::isfinite(speed) || speed < 0.0 || speed > 1.0) {
    return InvalidArgument("speed_scale", "must be in [0, 1] (0 = the cell's default)");
  }
  const double lift = request_->lift_m();
  if (!std::isfinite(lift) || lift < 0.0 || lift > 0.5) {
    return InvalidArgument("lift_m", "must be in [0, 0.5] m (0 = the cell's default)");
  }
  if (request_->has_place_pose()) {
    Result<Pose> place = FromProtoPose(request_->place_pose(), "place_pose");
    if (!place.ok()) return place.error();
  }
  Result<Pose> scene = FromProtoPose(request_->scene_pose(), "scene_pose");
  if (!scene.ok()) return scene.error();
  X_CellScene_ = *scene;
  Result<v1::CellAnnouncement> cell = registry_.Cell(request_->robot());
  if (!cell.ok()) return cell.error();
  cell_ = std::move(cell).value();
  // Plan for the robot's own gripper unless the caller described one.
  v1::PlanGraspsRequest plan = request_->plan();
  if (plan.gripper().max_opening_m() == 0.0 && cell_.arms_size() > 0) {
    const v1::GripperInfo& g = cell_.arms(0).gripper();
    plan.mutable_gripper()->set_max_opening_m(g.max_width_m());
    plan.mutable_gripper()->set_min_opening_m(g.min_width_m());
    plan.mutable_gripper()->set_max_force_n(g.max_force_n());
  }
  Result<PlanSettings> settings = ConvertPlanSettings(plan, service_.config);
  if (!settings.ok()) return settings.error();
  settings_ = std::move(settings).value();
  return std::nullopt;
}

void PickReactor::PlanOnWorker() {
  const StopToken stop([this]() -> std::optional<ErrorCode> {
    if (std::chrono::system_clock::now() >= context_->deadline()) {
      return ErrorCode::kDeadlineExceeded;
    }
    if (context_->IsCancelled()) return ErrorCode::kCancelled;
    std::lock_guard lock(job_state_->mu);
    if (job_state_->cancelled) return ErrorCode::kCancelled;
    return std::nullopt;
  });
  v1::PlanGraspsRequest plan = request_->plan();
  Result<PlanOutcome> outcome =
      RunPlanPipeline(plan, settings_, service_, ClientIdentity(*context_), stop);
  auto planning_done = [this] {
    std::lock_guard lock(job_state_->mu);
    job_state_->planning = false;
  };
  if (!outcome.ok()) {
    planning_done();
    return End(ToGrpcStatus(outcome.error()));
  }
  const PlanResult& result = outcome->plan;

  v1::PickResponse planned;
  planned.set_stage(v1::PICK_STAGE_PLANNED);
  planned.set_elapsed_ms(log_.ElapsedMs());
  if (result.grasps.empty()) {
    planned.set_stage(v1::PICK_STAGE_FAILED);
    planned.set_message("no grasp found: " + result.reason);
    Send(std::move(planned));
    planning_done();
    return End(grpc::Status::OK);
  }
  v1::PickJob job;
  job.set_target(request_->plan().target().class_name());
  for (const Grasp& grasp : result.grasps) {
    Grasp in_cell = grasp;
    in_cell.X_FG = X_CellScene_ * grasp.X_FG;
    ToProtoGrasp(in_cell, cell_.frame_id(), *job.add_grasps());
  }
  for (const DetectedObject& object : result.objects) {
    if (object.id != result.grasps.front().object_id) continue;
    OrientedBox box = object.collision_box;
    box.X_FB = X_CellScene_ * box.X_FB;
    ToProtoBox(box, cell_.frame_id(), *job.mutable_object_box());
  }
  if (request_->has_place_pose()) *job.mutable_place_pose() = request_->place_pose();
  job.set_speed_scale(request_->speed_scale());
  job.set_lift_m(request_->lift_m());
  *planned.mutable_grasp() = job.grasps(0);
  planned.set_message(std::to_string(job.grasps_size()) + " grasps planned");

  {
    std::lock_guard lock(job_state_->mu);
    job_state_->planning = false;
    if (job_state_->cancelled) {
      return End(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled before the job started"));
    }
    // Before the job exists: its progress (on the Attach thread) reads job_.
    job_ = job;
    job_state_->starting = true;
    Send(std::move(planned));
  }
  std::weak_ptr<JobState> state = job_state_;
  // Without job_state_->mu: the registry may call the listener (which takes it)
  // from a thread that holds the Attach stream's lock, and StartJob takes that
  // lock to send the job: holding both in opposite orders deadlocked.
  Result<std::string> job_id = registry_.StartJob(request_->robot(), std::move(job),
                                                  [state](const v1::JobProgress& p, bool terminal) {
                                                    if (auto s = state.lock()) {
                                                      std::lock_guard reactor_lock(s->mu);
                                                      if (s->reactor)
                                                        s->reactor->OnJobProgress(p, terminal);
                                                    }
                                                  });
  bool cancel_now = false;
  {
    std::lock_guard lock(job_state_->mu);
    job_state_->starting = false;
    // The job's progress may have ended the call meanwhile; once OnDone ran
    // (reactor reset, under this lock) context_ is gone.
    if (job_id.ok() && job_state_->reactor != nullptr) {
      {
        std::lock_guard id_lock(job_state_->id_mu);
        job_state_->job_id = *job_id;
      }
      log_.Add({"job", *job_id});
      AuditRobotCall(service_.logger, *context_, "pick_started", request_->robot(), *job_id,
                     grpc::Status::OK);
      cancel_now = job_state_->cancelled;  // the caller left while the job was being sent
    }
  }
  if (!job_id.ok()) return End(ToGrpcStatus(job_id.error()));
  if (cancel_now) {
    registry_.CancelJob(request_->robot(), *job_id, "the caller cancelled");
    End(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
  }
}

void PickReactor::OnJobProgress(const v1::JobProgress& progress, bool terminal) {
  v1::PickResponse response;
  response.set_job_id(progress.job_id());
  response.set_stage(progress.stage());
  response.set_arm(progress.arm());
  response.set_gripper_width_m(progress.gripper_width_m());
  response.set_grip_detected(progress.grip_detected());
  response.set_message(progress.message());
  response.set_elapsed_ms(log_.ElapsedMs());
  if (progress.grasp_index() < static_cast<std::uint32_t>(job_.grasps_size())) {
    *response.mutable_grasp() = job_.grasps(static_cast<int>(progress.grasp_index()));
  }
  Send(std::move(response));
  if (terminal) End(grpc::Status::OK);
}

void PickReactor::Send(v1::PickResponse response) { writer_.Send(std::move(response)); }

void PickReactor::End(const grpc::Status& status) {
  std::call_once(ended_, [&] {
    // End may run with job_state_->mu held (terminal progress) or not, and the
    // job's progress may end the call before the worker recorded job_id: id_mu.
    std::string job_id;
    {
      std::lock_guard id_lock(job_state_->id_mu);
      job_id = job_state_->job_id;
    }
    AuditRobotCall(service_.logger, *context_, "pick", request_->robot(), job_id, status);
    ticket_.reset();
    log_.Finish(status);
    writer_.FinishAfterWrites(status);
  });
}

void PickReactor::OnCancel() {
  std::string job_id;
  {
    std::lock_guard lock(job_state_->mu);
    job_state_->cancelled = true;
    // The planning task sees the stop token (or, while it sends the job, the
    // flag) and ends the call itself.
    if (job_state_->planning || job_state_->starting) return;
    job_id = job_state_->job_id;
  }
  if (!job_id.empty()) registry_.CancelJob(request_->robot(), job_id, "the caller cancelled");
  End(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
}

void PickReactor::OnDone() {
  {
    std::lock_guard lock(job_state_->mu);
    job_state_->reactor = nullptr;
  }
  Unref();
}

void PickReactor::Unref() {
  if (--refs_ == 0) delete this;
}

}  // namespace graspd::server
