#pragma once
// C++ client of graspd.v1.RobotService for operators and tools: Pick with its
// progress stream, ListRobots, EmergencyStop. Deadlines and x-request-id as
// GraspdClient (call_context.h). Thread-safe (gRPC stubs are).

#include <functional>
#include <memory>

#include <grpcpp/channel.h>
#include <grpcpp/support/status.h>

#include "client/graspd_client.h"
#include "graspd/v1/robot_service.grpc.pb.h"

namespace graspd::client {

// Called for each progress message of a Pick, in order.
using PickProgressHandler = std::function<void(const graspd::v1::PickResponse&)>;

class RobotClient {
 public:
  RobotClient(std::shared_ptr<grpc::Channel> channel, ClientOptions options);
  explicit RobotClient(ClientOptions options);

  // Streams the pick's progress to `on_progress` until the stream ends; the
  // status is the call's (OK even when the pick FAILED: see the last message).
  grpc::Status Pick(const graspd::v1::PickRequest& request, const PickProgressHandler& on_progress,
                    const CallOptions& call = {});
  grpc::Status ListRobots(graspd::v1::ListRobotsResponse* response, const CallOptions& call = {});
  // OK once graspd answered; `response->delivered()` is true only when the
  // bridge acknowledged the stop (else `reason()` says why: treat the robot as
  // still moving). `response` may be null.
  grpc::Status EmergencyStop(const std::string& robot, const std::string& reason,
                             const CallOptions& call = {},
                             graspd::v1::EmergencyStopResponse* response = nullptr);

 private:
  ClientOptions options_;
  std::unique_ptr<graspd::v1::RobotService::Stub> stub_;
};

}  // namespace graspd::client
