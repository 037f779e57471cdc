#pragma once
// graspd.v1.RobotService for a planning-only graspd (robot.enabled: false):
// every call ends at once with FAILED_PRECONDITION naming the key, so a bridge
// or operator pointed at the wrong graspd learns why instead of a bare
// UNIMPLEMENTED. Registered instead of RobotServiceImpl; stateless, thread-safe.

#include <grpcpp/grpcpp.h>

#include "graspd/v1/robot_service.grpc.pb.h"

namespace graspd::server {

inline constexpr char kRobotControlDisabledMessage[] =
    "robot control is off on this graspd (robot.enabled: false)";

class DisabledRobotService final : public v1::RobotService::CallbackService {
 public:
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
};

}  // namespace graspd::server
