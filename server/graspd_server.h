#pragma once
// The whole graspd server in one object: GraspPlanningService,
// DemonstrationService, CaptureService, RobotService, grpc.health.v1 (overall "" and each
// service) and
// server reflection, with the configured message-size and keepalive limits,
// the planning pool and the scene store. Tests start one in-process on "127.0.0.1:0".
// Start once; Shutdown is idempotent and thread-safe with respect to calls.

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "core/common/result.h"
#include "server/calls/service_context.h"
#include "server/config/server_config.h"
#include "server/logging/structured_logger.h"
#include "server/pool/planning_worker_pool.h"
#include "server/scenes/scene_store.h"

namespace graspd::server {

inline constexpr char kPlanningServiceName[] = "graspd.v1.GraspPlanningService";

class GraspPlanningServiceImpl;
class DemonstrationServiceImpl;
class CaptureServiceImpl;
class RobotServiceImpl;
class DisabledRobotService;
class ServerMetrics;
struct ServiceSample;

class GraspdServer {
 public:
  // `logger` null: one is made from the config (stderr). `hooks` are for tests.
  explicit GraspdServer(ServerConfig config, std::shared_ptr<StructuredLogger> logger = nullptr,
                        ServiceHooks hooks = {});
  ~GraspdServer();
  GraspdServer(const GraspdServer&) = delete;
  GraspdServer& operator=(const GraspdServer&) = delete;

  // Binds config.listen_address and starts serving; returns the bound port
  // (the chosen one for port 0). INVALID_ARGUMENT (field "listen_address") when
  // it cannot bind.
  Result<int> Start();

  // Health turns NOT_SERVING for every service; calls are still accepted, so
  // load balancers see the change while in-flight work drains.
  void BeginShutdown();
  // BeginShutdown, then stop accepting calls; in-flight calls get
  // config.drain_timeout_ms before they are cancelled; then the workers join.
  void Shutdown();
  // Blocks until Shutdown has completed (from another thread).
  void Wait();

  int port() const { return port_; }
  // The bound /metrics port; 0 without metrics.listen_address.
  int metrics_port() const { return metrics_port_; }
  const ServerConfig& config() const { return config_; }
  const PlanningWorkerPool& pool() const { return *pool_; }
  const SceneStore& scenes() const { return *scenes_; }
  const ServiceCounters& counters() const { return context_->counters; }
  const CallAdmission& admission() const { return *admission_; }
  const ByteBudget& decode_budget() const { return *decode_budget_; }
  const ByteBudget& capture_budget() const { return *capture_budget_; }

 private:
  // What /metrics samples at each scrape.
  ServiceSample SampleService() const;

  ServerConfig config_;
  std::shared_ptr<StructuredLogger> logger_;
  std::unique_ptr<PlanningWorkerPool> pool_;
  std::unique_ptr<SceneStore> scenes_;
  std::unique_ptr<ByteBudget> decode_budget_;   // outlives every call's reservation
  std::unique_ptr<ByteBudget> capture_budget_;  // same
  std::unique_ptr<ServiceContext> context_;
  std::unique_ptr<CallAdmission> admission_;  // outlives every call's ticket
  std::unique_ptr<ServerMetrics> metrics_;    // outlives server_ (its interceptor)
  std::unique_ptr<GraspPlanningServiceImpl> service_;
  std::unique_ptr<DemonstrationServiceImpl> demonstration_service_;
  std::unique_ptr<CaptureServiceImpl> capture_service_;
  std::unique_ptr<RobotServiceImpl> robot_service_;               // null with robot.enabled: false
  std::unique_ptr<DisabledRobotService> disabled_robot_service_;  // robot.enabled: false
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  int metrics_port_ = 0;
  std::mutex mu_;
  bool shut_down_ = false;
};

}  // namespace graspd::server
