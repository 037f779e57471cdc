#include "server/robot/robot_service.h"

#include "server/conversion/status_mapping.h"
#include "server/robot/attach_reactor.h"
#include "server/robot/pick_reactor.h"
#include "server/security/robot_access.h"
#include "server/security/robot_audit.h"

namespace graspd::server {

RobotServiceImpl::RobotServiceImpl(ServiceContext& context, RobotServiceConfig config)
    : context_(context),
      config_(config),
      registry_(config.max_robots, context.hooks.before_job_send) {
  heartbeats_ = std::thread([this] { HeartbeatLoop(); });
}

RobotServiceImpl::~RobotServiceImpl() { Shutdown(); }

void RobotServiceImpl::Shutdown() {
  {
    std::lock_guard lock(mu_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (heartbeats_.joinable()) heartbeats_.join();
  registry_.CloseAll("the server is shutting down");
}

void RobotServiceImpl::HeartbeatLoop() {
  const auto period = std::chrono::milliseconds(config_.heartbeat_period_ms);
  const auto timeout = std::chrono::milliseconds(config_.heartbeat_timeout_ms);
  std::unique_lock lock(mu_);
  while (!wake_.wait_for(lock, period, [this] { return stopping_; })) {
    lock.unlock();
    registry_.Tick(timeout);
    lock.lock();
  }
}

grpc::ServerBidiReactor<v1::AttachRequest, v1::AttachResponse>* RobotServiceImpl::Attach(
    grpc::CallbackServerContext* context) {
  return new AttachReactor(context_, registry_, config_, context);
}

grpc::ServerWriteReactor<v1::PickResponse>* RobotServiceImpl::Pick(
    grpc::CallbackServerContext* context, const v1::PickRequest* request) {
  return new PickReactor(context_, registry_, context, request);
}

grpc::ServerUnaryReactor* RobotServiceImpl::ListRobots(grpc::CallbackServerContext* context,
                                                       const v1::ListRobotsRequest* /*request*/,
                                                       v1::ListRobotsResponse* response) {
  for (v1::RobotInfo& info : registry_.List()) *response->add_robots() = std::move(info);
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

grpc::ServerUnaryReactor* RobotServiceImpl::EmergencyStop(grpc::CallbackServerContext* context,
                                                          const v1::EmergencyStopRequest* request,
                                                          v1::EmergencyStopResponse* response) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  if (request->robot().empty()) {
    reactor->Finish(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "robot: is empty"));
    return reactor;
  }
  // Security (server/security): the token's robots, and the audit line of every stop.
  const auto audit = [&](const grpc::Status& outcome) {
    AuditRobotCall(context_.logger, *context, "emergency_stop", request->robot(), "", outcome);
  };
  if (grpc::Status access = CheckRobotAccess(*context, request->robot()); !access.ok()) {
    audit(access);
    reactor->Finish(access);
    return reactor;
  }
  const std::string reason = request->reason().empty() ? "emergency stop" : request->reason();
  // Answered once the bridge acknowledges, or not (the ack timeout passed, or
  // its stream ended first), on whichever thread learns it.
  MaybeError not_found = registry_.EmergencyStop(
      request->robot(), reason, std::chrono::milliseconds(config_.emergency_stop_ack_timeout_ms),
      [this, context, request, reactor, response](bool delivered, const std::string& why) {
        response->set_delivered(delivered);
        response->set_reason(why);
        // The audit line's outcome says whether the stop reached the bridge.
        AuditRobotCall(context_.logger, *context, "emergency_stop", request->robot(), "",
                       delivered
                           ? grpc::Status::OK
                           : grpc::Status(grpc::StatusCode::UNAVAILABLE, "not delivered: " + why));
        reactor->Finish(grpc::Status::OK);
      });
  if (not_found) {
    const grpc::Status status = ToGrpcStatus(*not_found);
    audit(status);
    reactor->Finish(status);
  }
  return reactor;
}

}  // namespace graspd::server
