#pragma once
// What every graspd call reactor shares: the config, the planning pool, the
// scene store, the logger, test hooks, counters and call admission. Owned by GraspdServer and
// outlives every call. Thread-safe (the referenced parts are).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "server/config/server_config.h"
#include "server/limits/byte_budget.h"
#include "server/limits/call_admission.h"
#include "server/limits/decode_admission.h"
#include "server/logging/structured_logger.h"
#include "server/models/pipeline_models.h"
#include "server/pool/planning_worker_pool.h"
#include "server/scenes/scene_store.h"

namespace graspd::server {

// Test-only seams; production leaves them empty.
struct ServiceHooks {
  // Runs on the worker, after the queue and before the first stage of a plan.
  std::function<void()> before_plan;
  // Runs on a Pick's worker once its job is registered on the robot, just
  // before the job is sent to the bridge (RobotRegistry::StartJob).
  std::function<void()> before_job_send;
};

struct ServiceCounters {
  std::atomic<std::uint64_t> plans_started{0};    // picked up by a worker
  std::atomic<std::uint64_t> plans_succeeded{0};  // answered OK
  std::atomic<std::uint64_t> plans_stopped{0};    // ended by deadline or cancellation
  std::atomic<std::uint64_t> stages_run{0};       // stop checks passed (stages started)
};

struct ServiceContext {
  const ServerConfig& config;
  PlanningWorkerPool& pool;
  SceneStore& scenes;
  StructuredLogger& logger;
  ServiceHooks hooks;
  ServiceCounters counters;
  // Loaded by GraspdServer::Start before the first call; immutable afterwards.
  std::shared_ptr<const PipelineModels> models;
  // limits.*: per-client in-flight calls, sessions, idle sessions. Null only in
  // tests that build a context by hand (everything is admitted).
  CallAdmission* admission = nullptr;
  // limits.max_decoded_bytes_in_flight and capture.max_total_bytes_all_captures.
  // Null only in tests that build a context by hand (no budget).
  ByteBudget* decode_budget = nullptr;
  ByteBudget* capture_budget = nullptr;

  // A ticket every call holds while it runs (RESOURCE_EXHAUSTED naming the limit).
  Result<AdmissionTicket> AdmitCall(const grpc::ServerContextBase& context) {
    if (admission == nullptr) return AdmissionTicket{};
    return admission->AdmitCall(context);
  }
  // The limits one decode runs under; `held` keeps its bytes of the in-flight
  // budget until the call is done with the decoded data (decode_admission.h).
  DecodeLimits DecodeLimitsFor(ByteReservation& held) const {
    return ServiceDecodeLimits(config.limits, decode_budget, held);
  }
  // Same for a streaming session of `kind` (CallAdmission::AdmitSession).
  Result<AdmissionTicket> AdmitSession(const grpc::ServerContextBase& context,
                                       const std::string& kind, IdleCallback on_idle) {
    if (admission == nullptr) return AdmissionTicket{};
    return admission->AdmitSession(context, kind, std::move(on_idle));
  }
};

}  // namespace graspd::server
