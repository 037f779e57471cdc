#include "server/robot/disabled_robot_service.h"

namespace graspd::server {
namespace {

grpc::Status Disabled() {
  return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, kRobotControlDisabledMessage);
}

// Streams that finish before reading or writing anything; they delete themselves.
class RefusedAttach final : public grpc::ServerBidiReactor<v1::AttachRequest, v1::AttachResponse> {
 public:
  RefusedAttach() { Finish(Disabled()); }
  void OnDone() override { delete this; }
};

class RefusedPick final : public grpc::ServerWriteReactor<v1::PickResponse> {
 public:
  RefusedPick() { Finish(Disabled()); }
  void OnDone() override { delete this; }
};

grpc::ServerUnaryReactor* RefusedUnary(grpc::CallbackServerContext* context) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(Disabled());
  return reactor;
}

}  // namespace

grpc::ServerBidiReactor<v1::AttachRequest, v1::AttachResponse>* DisabledRobotService::Attach(
    grpc::CallbackServerContext* /*context*/) {
  return new RefusedAttach();
}

grpc::ServerWriteReactor<v1::PickResponse>* DisabledRobotService::Pick(
    grpc::CallbackServerContext* /*context*/, const v1::PickRequest* /*request*/) {
  return new RefusedPick();
}

grpc::ServerUnaryReactor* DisabledRobotService::ListRobots(grpc::CallbackServerContext* context,
                                                           const v1::ListRobotsRequest* /*request*/,
                                                           v1::ListRobotsResponse* /*response*/) {
  return RefusedUnary(context);
}

grpc::ServerUnaryReactor* DisabledRobotService::EmergencyStop(
    grpc::CallbackServerContext* context, const v1::EmergencyStopRequest* /*request*/,
    v1::EmergencyStopResponse* /*response*/) {
  return RefusedUnary(context);
}

}  // namespace graspd::server
