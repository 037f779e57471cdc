#include "server/graspd_server.h"

#include <chrono>
#include <vector>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include "server/capture/capture_service.h"
#include "server/demonstration/demonstration_service.h"
#include "server/metrics/server_metrics.h"
#include "server/planning/grasp_planning_service.h"
#include "server/robot/disabled_robot_service.h"
#include "server/robot/robot_service.h"
#include "server/security/listen_exposure.h"
#include "server/security/server_credentials.h"

namespace graspd::server {

GraspdServer::GraspdServer(ServerConfig config, std::shared_ptr<StructuredLogger> logger,
                           ServiceHooks hooks)
    : config_(std::move(config)), logger_(std::move(logger)) {
  if (!logger_) logger_ = std::make_shared<StructuredLogger>(config_.log_format, config_.log_level);
  pool_ = std::make_unique<PlanningWorkerPool>(EffectiveWorkerThreads(config_),
                                               static_cast<std::size_t>(config_.queue_capacity));
  scenes_ = std::make_unique<SceneStore>(config_.scene_store);
  decode_budget_ = std::make_unique<ByteBudget>(config_.limits.max_decoded_bytes_in_flight,
                                                "limits.max_decoded_bytes_in_flight");
  capture_budget_ = std::make_unique<ByteBudget>(config_.capture.max_total_bytes_all_captures,
                                                 "capture.max_total_bytes_all_captures");
  context_.reset(
      new ServiceContext{config_, *pool_, *scenes_, *logger_, std::move(hooks), {}, nullptr});
  admission_ = std::make_unique<CallAdmission>(config_.limits);
  context_->admission = admission_.get();
  context_->decode_budget = decode_budget_.get();
  context_->capture_budget = capture_budget_.get();
  service_ = std::make_unique<GraspPlanningServiceImpl>(*context_);
  demonstration_service_ =
      std::make_unique<DemonstrationServiceImpl>(*context_, config_.demonstration);
  capture_service_ = std::make_unique<CaptureServiceImpl>(*context_);
  if (config_.robot.enabled) {
    robot_service_ = std::make_unique<RobotServiceImpl>(*context_, config_.robot);
  } else {
    disabled_robot_service_ = std::make_unique<DisabledRobotService>();
  }
}

GraspdServer::~GraspdServer() { Shutdown(); }

Result<int> GraspdServer::Start() {
  GRASPD_CHECK_MSG(server_ == nullptr, "GraspdServer::Start called twice");
  // Before anything binds or loads: a port the network reaches must not take
  // tokens in plaintext nor move robots without credentials (listen_exposure.h).
  if (MaybeError e = CheckListenExposure(config_)) return *e;
  if (config_.robot.enabled && config_.insecure_robot_control) {
    logger_->Log(LogSeverity::kWarn, "insecure_robot_control",
                 {{"listen_address", config_.listen_address},
                  {"in_effect", RobotControlIsInsecure(config_)},
                  {"note", std::string("anyone who can reach this port can attach bridges, pick "
                                       "and stop robots without TLS or a token")}});
  }
  Result<std::shared_ptr<const PipelineModels>> models = PipelineModels::Load(config_);
  if (!models.ok()) return models.error();
  context_->models = std::move(models).value();
  Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      MakeServerCredentials(config_.tls, config_.auth);
  if (!credentials.ok()) return credentials.error();
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();

  grpc::ServerBuilder builder;
  if (!config_.metrics.listen_address.empty()) {
    metrics_ = std::make_unique<ServerMetrics>([this] { return SampleService(); });
    Result<int> metrics_port = metrics_->Serve(config_.metrics.listen_address);
    if (!metrics_port.ok()) return metrics_port.error();
    metrics_port_ = *metrics_port;
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> creators;
    creators.push_back(metrics_->MakeInterceptorFactory());
    builder.experimental().SetInterceptorCreators(std::move(creators));
  }
  builder.AddChannelArgument(GRPC_ARG_MAX_CONCURRENT_STREAMS,
                             config_.limits.max_concurrent_streams);
  builder.AddListeningPort(config_.listen_address, *credentials, &port_);
  builder.RegisterService(service_.get());
  builder.RegisterService(demonstration_service_.get());
  builder.RegisterService(capture_service_.get());
  if (robot_service_ != nullptr) {
    builder.RegisterService(robot_service_.get());
  } else {
    builder.RegisterService(disabled_robot_service_.get());
  }
  builder.SetMaxReceiveMessageSize(static_cast<int>(config_.max_message_bytes));
  builder.SetMaxSendMessageSize(static_cast<int>(config_.max_message_bytes));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, config_.keepalive_time_ms);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, config_.keepalive_timeout_ms);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS,
                             config_.keepalive_permit_without_calls ? 1 : 0);
  server_ = builder.BuildAndStart();
  if (server_ == nullptr || port_ == 0) {
    server_.reset();
    return InvalidArgument("listen_address", "cannot listen on '" + config_.listen_address + "'");
  }
  server_->GetHealthCheckService()->SetServingStatus(kPlanningServiceName, true);
  server_->GetHealthCheckService()->SetServingStatus(kDemonstrationServiceName, true);
  server_->GetHealthCheckService()->SetServingStatus(kCaptureServiceName, true);
  server_->GetHealthCheckService()->SetServingStatus(kRobotServiceName, config_.robot.enabled);
  logger_->Log(LogSeverity::kInfo, "started",
               {{"listen_address", config_.listen_address},
                {"port", std::int64_t{port_}},
                {"worker_threads", std::int64_t{pool_->threads()}},
                {"queue_capacity", std::int64_t{config_.queue_capacity}},
                {"robot_control", config_.robot.enabled},
                {"max_message_bytes", config_.max_message_bytes},
                {"detector", context_->models->detector ? config_.detector.model_path : "none"},
                {"depth_planner", context_->models->depth_planner().name()}});
  return port_;
}

ServiceSample GraspdServer::SampleService() const {
  ServiceSample sample;
  sample.planning_queue_depth = static_cast<std::int64_t>(pool_->queued());
  sample.planning_workers_busy = static_cast<std::int64_t>(pool_->running());
  const AdmissionStats stats = admission_->stats();
  sample.sessions_open = stats.sessions_open;
  sample.limit_rejections = {
      {"limits.max_sessions", stats.rejected_max_sessions},
      {"limits.max_in_flight_per_client", stats.rejected_max_in_flight_per_client},
      {"limits.session_idle_timeout_ms", stats.ended_idle}};
  return sample;
}

void GraspdServer::BeginShutdown() {
  if (server_ == nullptr) return;
  // Every registered service, "" included, reads NOT_SERVING from now on.
  server_->GetHealthCheckService()->Shutdown();
}

void GraspdServer::Shutdown() {
  std::lock_guard lock(mu_);
  if (shut_down_) return;
  shut_down_ = true;
  if (server_ != nullptr) {
    logger_->Log(LogSeverity::kInfo, "shutting_down",
                 {{"drain_timeout_ms", std::int64_t{config_.drain_timeout_ms}}});
    BeginShutdown();
    // Bridges' Attach streams never end on their own: close them so the drain can finish.
    if (robot_service_ != nullptr) robot_service_->Shutdown();
    server_->Shutdown(std::chrono::system_clock::now() +
                      std::chrono::milliseconds(config_.drain_timeout_ms));
  }
  // Cancelled calls still queued are answered (CANCELLED) before the threads join.
  pool_->Shutdown();
  if (server_ != nullptr) logger_->Log(LogSeverity::kInfo, "stopped", {});
  logger_->Flush();
}

void GraspdServer::Wait() {
  if (server_ != nullptr) server_->Wait();
}

}  // namespace graspd::server
