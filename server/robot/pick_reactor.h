#pragma once
// RobotService.Pick: validate → plan on the request's scene (any PlanGrasps
// route, on the planning pool) → grasps into the cell's frame → the job to the
// robot's bridge → its progress streamed until PLACED, LIFTED without a place
// pose, or FAILED; then OK. A caller that cancels (or whose deadline passes)
// cancels the job on the bridge. A session for admission (limits.max_sessions,
// limits.max_in_flight_per_client; no idle timeout: the client sends nothing
// after the request). Deletes itself when gRPC is done with it.

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include <grpcpp/grpcpp.h>

#include "core/common/geometry.h"
#include "graspd/v1/robot_service.pb.h"
#include "server/calls/call_log.h"
#include "server/calls/service_context.h"
#include "server/conversion/plan_request_conversion.h"
#include "server/robot/queued_stream_writer.h"
#include "server/robot/robot_registry.h"

namespace graspd::server {

class PickReactor : public grpc::ServerWriteReactor<v1::PickResponse> {
 public:
  PickReactor(ServiceContext& service, RobotRegistry& registry,
              grpc::CallbackServerContext* context, const v1::PickRequest* request);

  void OnWriteDone(bool ok) override { writer_.WriteDone(ok); }
  void OnCancel() override;
  void OnDone() override;

 private:
  // Shared with the job listener, which may outlive this reactor. `mu` also
  // guards the job's progress through this call (planning, starting, job_id,
  // cancelled) and job_. Never held while calling the registry: the registry
  // calls the listener, which takes it (a lock-order cycle with the Attach
  // stream otherwise).
  struct JobState {
    std::mutex mu;
    PickReactor* reactor = nullptr;
    bool planning = false;
    bool starting = false;  // StartJob in progress: a cancel waits for its job_id
    bool cancelled = false;
    std::mutex id_mu;    // job_id's own lock (End reads it with or without mu); after mu
    std::string job_id;  // written under mu and id_mu
  };

  MaybeError Validate();
  void PlanOnWorker();
  void OnJobProgress(const v1::JobProgress& progress, bool terminal);
  void Send(v1::PickResponse response);
  void End(const grpc::Status& status);
  // gRPC holds one reference until OnDone, the planning task one while it runs.
  void Unref();

  ServiceContext& service_;
  RobotRegistry& registry_;
  grpc::CallbackServerContext* context_;
  const v1::PickRequest* request_;
  CallLog log_;
  QueuedStreamWriter<PickReactor, v1::PickResponse> writer_;
  std::shared_ptr<JobState> job_state_;
  PlanSettings settings_;
  v1::CellAnnouncement cell_;
  v1::PickJob job_;  // as sent; progress names its grasps by index
  Pose X_CellScene_ = Pose::Identity();
  std::atomic<int> refs_{1};
  std::once_flag ended_;
  AdmissionTicket ticket_;
};

}  // namespace graspd::server
