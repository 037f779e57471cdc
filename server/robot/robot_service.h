#pragma once
// graspd.v1.RobotService on gRPC's callback API: bridges Attach, clients Pick,
// ListRobots and EmergencyStop (robot_registry.h holds the attached robots).
// A background thread sends heartbeats to every bridge each
// heartbeat_period_ms, detaches bridges silent for heartbeat_timeout_ms, ends
// Attach streams that did not announce within announce_timeout_ms and answers
// emergency stops not acknowledged within emergency_stop_ack_timeout_ms
// (delivered = false). EmergencyStop answers delivered = true only on the
// bridge's acknowledgement.
// Thread-safe. Shutdown (idempotent; also run by the destructor) ends every
// Attach stream so the server can drain.

#include <condition_variable>
#include <mutex>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "server/calls/service_context.h"
#include "server/config/robot_config.h"
#include "server/robot/robot_registry.h"

namespace graspd::server {

inline constexpr char kRobotServiceName[] = "graspd.v1.RobotService";

class RobotServiceImpl final : public v1::RobotService::CallbackService {
 public:
  RobotServiceImpl(ServiceContext& context, RobotServiceConfig config);
  ~RobotServiceImpl() override;

  grpc::ServerBidiReactor<v1::AttachRequest, v1::AttachResponse>* Attach(
      grpc::CallbackServerContext* context) override;
  grpc::ServerWriteReactor<v1::PickResponse>* Pick(grpc::CallbackServerContext* context,
                                                   const v1::PickRequest* request) override;
  grpc::ServerUnaryReactor* ListRobots(grpc::CallbackServerContext* context,
                                       const v1::ListRobotsRequest* request,
                                       v1::ListRobotsResponse* response) override;
  grpc::ServerUnaryReactor* EmergencyStop(grpc::CallbackServerContext* context,
                                          const v1::EmergencyStopRequest* request,
                                          v1::EmergencyStopResponse* response) override;

  void Shutdown();
  const RobotRegistry& registry() const { return registry_; }

 private:
  void HeartbeatLoop();

  ServiceContext& context_;
  const RobotServiceConfig config_;
  RobotRegistry registry_;
  std::mutex mu_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread heartbeats_;
};

}  // namespace graspd::server
