#include "server/robot/attach_reactor.h"

#include "server/calls/request_id.h"
#include "server/conversion/status_mapping.h"
#include "server/security/robot_access.h"
#include "server/security/robot_audit.h"

namespace graspd::server {

// The registry's handle on this stream; it outlives the reactor safely. Under
// mu_ it touches only the stream's writer (never the registry nor a Pick), so
// it cannot take part in a lock-order cycle.
class AttachReactor::Link : public RobotLink {
 public:
  explicit Link(AttachReactor* reactor) : reactor_(reactor) {}
  bool Send(v1::AttachResponse message) override {
    std::lock_guard lock(mu_);
    return reactor_ != nullptr && reactor_->writer_.Send(std::move(message));
  }
  void Close(ErrorCode code, const std::string& message) override {
    std::lock_guard lock(mu_);
    if (reactor_) reactor_->EndStream(grpc::Status(ToGrpcCode(code), message));
  }
  void Reset() {
    std::lock_guard lock(mu_);
    reactor_ = nullptr;
  }

 private:
  std::mutex mu_;
  AttachReactor* reactor_;
};

AttachReactor::AttachReactor(ServiceContext& service, RobotRegistry& registry,
                             const RobotServiceConfig& config, grpc::CallbackServerContext* context)
    : registry_(registry),
      config_(config),
      logger_(service.logger),
      context_(context),
      log_(service.logger, "/graspd.v1.RobotService/Attach", RequestIdFor(*context),
           context->peer()),
      writer_(this),
      link_(std::make_shared<Link>(this)) {
  registry_.AwaitAnnouncement(link_, std::chrono::milliseconds(config_.announce_timeout_ms));
  StartRead(&request_);
}

void AttachReactor::OnReadDone(bool ok) {
  if (!ok) return End(grpc::Status::OK, "the bridge closed the stream");
  Handle(request_);
  request_.Clear();
  if (!ended_flag_.load()) StartRead(&request_);
}

void AttachReactor::Handle(const v1::AttachRequest& request) {
  if (robot_.empty()) {
    if (!request.has_announce()) {
      return End(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                              "announce: the first message must announce the cell"),
                 "no announcement");
    }
    // Security (server/security): the token's robots, and the audit line of every attach.
    const std::string& announced = request.announce().robot_name();
    if (grpc::Status access = CheckRobotAccess(*context_, announced); !access.ok()) {
      AuditRobotCall(logger_, *context_, "attach", announced, "", access);
      return End(access, access.error_message());
    }
    Result<std::uint64_t> generation = registry_.Attach(request.announce(), link_);
    if (!generation.ok()) {
      const Error& e = generation.error();
      grpc::Status status = ToGrpcStatus(e);
      if (e.code == ErrorCode::kFailedPrecondition && e.field == "announce.robot_name") {
        status = grpc::Status(grpc::StatusCode::ALREADY_EXISTS, e.ToString());
      }
      AuditRobotCall(logger_, *context_, "attach", announced, "", status);
      return End(status, e.ToString());
    }
    AuditRobotCall(logger_, *context_, "attach", announced, "", grpc::Status::OK);
    robot_ = request.announce().robot_name();
    generation_ = *generation;
    log_.Add({"robot", robot_});
    v1::AttachResponse attached;
    attached.mutable_attached()->set_robot_name(robot_);
    attached.mutable_attached()->set_heartbeat_timeout_ms(
        static_cast<std::uint32_t>(config_.heartbeat_timeout_ms));
    writer_.Send(std::move(attached));
    return;
  }
  registry_.NoteMessage(robot_, generation_);
  switch (request.message_case()) {
    case v1::AttachRequest::kArmState:
      registry_.UpdateArmState(robot_, request.arm_state());
      break;
    case v1::AttachRequest::kProgress:
      registry_.ReportProgress(robot_, request.progress());
      break;
    case v1::AttachRequest::kHeartbeat:
      break;
    case v1::AttachRequest::kEmergencyStopAck:
      registry_.AcknowledgeStop(robot_, generation_, request.emergency_stop_ack().stop_id());
      break;
    case v1::AttachRequest::kAnnounce:
      End(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                       "announce: the cell was already announced on this stream"),
          "second announcement");
      break;
    case v1::AttachRequest::MESSAGE_NOT_SET:
      End(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "message: empty AttachRequest"),
          "empty message");
      break;
  }
}

void AttachReactor::End(grpc::Status status, const std::string& reason) {
  EndStream(std::move(status));
  if (!robot_.empty()) registry_.Detach(robot_, generation_, reason);
}

void AttachReactor::EndStream(grpc::Status status) {
  std::call_once(ended_, [&] {
    ended_flag_ = true;
    log_.Finish(status);
    writer_.FinishAfterWrites(std::move(status));
  });
}

void AttachReactor::OnCancel() {
  End(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"), "the stream was cancelled");
}

void AttachReactor::OnDone() {
  link_->Reset();
  if (!robot_.empty()) registry_.Detach(robot_, generation_, "the stream ended");
  delete this;
}

}  // namespace graspd::server
