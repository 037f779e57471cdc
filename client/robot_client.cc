#include "client/robot_client.h"

#include "client/call_context.h"

namespace graspd::client {

RobotClient::RobotClient(std::shared_ptr<grpc::Channel> channel, ClientOptions options)
    : options_(std::move(options)), stub_(graspd::v1::RobotService::NewStub(std::move(channel))) {}

RobotClient::RobotClient(ClientOptions options)
    : RobotClient(CreateClientChannel(options), options) {}

grpc::Status RobotClient::Pick(const graspd::v1::PickRequest& request,
                               const PickProgressHandler& on_progress, const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  std::unique_ptr<grpc::ClientReader<graspd::v1::PickResponse>> reader =
      stub_->Pick(&context, request);
  graspd::v1::PickResponse progress;
  while (reader->Read(&progress)) {
    if (on_progress) on_progress(progress);
  }
  return reader->Finish();
}

grpc::Status RobotClient::ListRobots(graspd::v1::ListRobotsResponse* response,
                                     const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  return stub_->ListRobots(&context, graspd::v1::ListRobotsRequest(), response);
}

grpc::Status RobotClient::EmergencyStop(const std::string& robot, const std::string& reason,
                                        const CallOptions& call,
                                        graspd::v1::EmergencyStopResponse* response) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  graspd::v1::EmergencyStopRequest request;
  request.set_robot(robot);
  request.set_reason(reason);
  graspd::v1::EmergencyStopResponse ignored;
  return stub_->EmergencyStop(&context, request, response != nullptr ? response : &ignored);
}

}  // namespace graspd::client
