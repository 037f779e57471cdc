#include "server/planning/plan_grasps_reactor.h"

#include "core/common/stage_timing.h"
#include "server/calls/request_id.h"
#include "server/conversion/plan_response_conversion.h"
#include "server/conversion/status_mapping.h"
#include "server/planning/plan_pipelines.h"
#include "server/security/client_identity.h"

namespace graspd::server {
namespace {

bool IsStop(ErrorCode code) {
  return code == ErrorCode::kDeadlineExceeded || code == ErrorCode::kCancelled;
}

}  // namespace

PlanGraspsReactor::PlanGraspsReactor(ServiceContext& service, grpc::CallbackServerContext* context,
                                     const v1::PlanGraspsRequest* request,
                                     v1::PlanGraspsResponse* response)
    : service_(service),
      context_(context),
      request_(request),
      response_(response),
      log_(service.logger, "/graspd.v1.GraspPlanningService/PlanGrasps", RequestIdFor(*context),
           context->peer()) {
  context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
  Result<AdmissionTicket> ticket = service_.AdmitCall(*context_);
  if (!ticket.ok()) {
    Reply(ToGrpcStatus(ticket.error()));
    return;
  }
  ticket_ = std::move(ticket).value();
  Result<PlanSettings> settings = ConvertPlanSettings(*request_, service_.config);
  if (!settings.ok()) {
    Reply(ToGrpcStatus(settings.error()));
    return;
  }
  settings_ = std::move(settings).value();
  submitted_ = std::chrono::steady_clock::now();
  if (!service_.pool.TrySubmit([this] { RunOnWorker(); })) {
    Reply(grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        "planning queue full (capacity " + std::to_string(service_.pool.queue_capacity()) + ")"));
  }
}

std::optional<ErrorCode> PlanGraspsReactor::StopReason() const {
  if (std::chrono::system_clock::now() >= context_->deadline()) {
    return ErrorCode::kDeadlineExceeded;
  }
  if (cancelled_.load() || context_->IsCancelled()) return ErrorCode::kCancelled;
  return std::nullopt;
}

void PlanGraspsReactor::RunOnWorker() {
  ServiceCounters& counters = service_.counters;
  ++counters.plans_started;
  const double queue_wait_ms = MillisecondsSince(submitted_);
  if (service_.hooks.before_plan) service_.hooks.before_plan();

  const StopToken stop([this, &counters]() -> std::optional<ErrorCode> {
    std::optional<ErrorCode> reason = StopReason();
    if (!reason) ++counters.stages_run;
    return reason;
  });
  auto fail = [&](const Error& error) {
    if (IsStop(error.code)) ++counters.plans_stopped;
    Reply(ToGrpcStatus(error));
  };

  Result<PlanOutcome> outcome =
      RunPlanPipeline(*request_, settings_, service_, ClientIdentity(*context_), stop);
  if (!outcome.ok()) return fail(outcome.error());
  const PlanResult& result = outcome->plan;

  AddStageTiming("queue_wait", queue_wait_ms, *response_);
  AddStageTiming("decode", outcome->decode_ms, *response_);
  FillPlanResponse(result, outcome->frame_id, settings_.planner, *response_);
  for (const Detection& d : outcome->detections) {
    ToProtoDetection(d, *response_->add_detections());
  }
  if (outcome->arm_choice) {
    FillArmChoice(*outcome->arm_choice, settings_.arms, *response_->mutable_arm_choice());
  }
  response_->set_request_id(log_.request_id());
  response_->set_total_ms(log_.ElapsedMs());
  log_.Add({"objects", static_cast<std::int64_t>(result.objects.size())});
  log_.Add({"grasps", static_cast<std::int64_t>(result.grasps.size())});
  ++counters.plans_succeeded;
  Reply(grpc::Status::OK);
}

void PlanGraspsReactor::Reply(const grpc::Status& status) {
  ticket_.reset();  // before the client hears the outcome, so its next call is admitted
  log_.Finish(status);
  Finish(status);  // `this` may be deleted from here on
}

}  // namespace graspd::server
