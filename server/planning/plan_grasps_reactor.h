#pragma once
// One PlanGrasps call. On the gRPC thread it validates and converts the
// request and submits it to the planning pool (RESOURCE_EXHAUSTED when the
// queue is full); on the worker it decodes the scene and runs the planner,
// checking the deadline and cancellation between stages (DEADLINE_EXCEEDED /
// CANCELLED, and the work stops). Holds an admission ticket
// (limits.max_in_flight_per_client) until it replies. Deletes itself when gRPC
// is done with it.

#include <atomic>
#include <chrono>
#include <memory>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/call_log.h"
#include "server/calls/service_context.h"
#include "server/conversion/plan_request_conversion.h"

namespace graspd::server {

class PlanGraspsReactor final : public grpc::ServerUnaryReactor {
 public:
  PlanGraspsReactor(ServiceContext& service, grpc::CallbackServerContext* context,
                    const v1::PlanGraspsRequest* request, v1::PlanGraspsResponse* response);

  void OnCancel() override { cancelled_ = true; }
  void OnDone() override { delete this; }

 private:
  void RunOnWorker();
  std::optional<ErrorCode> StopReason() const;
  void Reply(const grpc::Status& status);

  ServiceContext& service_;
  grpc::CallbackServerContext* context_;
  const v1::PlanGraspsRequest* request_;
  v1::PlanGraspsResponse* response_;
  CallLog log_;
  std::atomic<bool> cancelled_{false};
  std::chrono::steady_clock::time_point submitted_;
  PlanSettings settings_;
  AdmissionTicket ticket_;
};

}  // namespace graspd::server
