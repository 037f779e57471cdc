#pragma once
// RobotService.Attach: one bridge's bidi stream. The first message must
// announce the cell, within robot.announce_timeout_ms (else DEADLINE_EXCEEDED);
// the robot is then in the registry until the stream ends
// (bridge closed, cancelled, silent past the heartbeat timeout, or the server
// shuts down), and its running job fails when it leaves. The bridge
// acknowledges emergency stops (RobotRegistry::AcknowledgeStop). Reads are handled on
// gRPC's callback thread (they are small and must not wait behind planning
// work); writes come from any thread through the registry's RobotLink.
// Deletes itself when gRPC is done with it.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/robot_service.pb.h"
#include "server/calls/call_log.h"
#include "server/calls/service_context.h"
#include "server/config/robot_config.h"
#include "server/robot/queued_stream_writer.h"
#include "server/robot/robot_registry.h"

namespace graspd::server {

class AttachReactor : public grpc::ServerBidiReactor<v1::AttachRequest, v1::AttachResponse> {
 public:
  AttachReactor(ServiceContext& service, RobotRegistry& registry, const RobotServiceConfig& config,
                grpc::CallbackServerContext* context);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override { writer_.WriteDone(ok); }
  void OnCancel() override;
  void OnDone() override;

 private:
  class Link;
  void Handle(const v1::AttachRequest& request);
  // Ends the stream and detaches the robot (on the reactor's own thread).
  void End(grpc::Status status, const std::string& reason);
  // Ends the stream only: what the Link does, under its mutex, so it calls
  // nothing outside the stream (the registry detaches the robot itself).
  void EndStream(grpc::Status status);

  RobotRegistry& registry_;
  const RobotServiceConfig& config_;
  StructuredLogger& logger_;              // the robot_audit lines
  grpc::CallbackServerContext* context_;  // the caller's token (robot_access.h)
  CallLog log_;
  QueuedStreamWriter<AttachReactor, v1::AttachResponse> writer_;
  std::shared_ptr<Link> link_;
  v1::AttachRequest request_;
  std::string robot_;  // set once attached
  std::uint64_t generation_ = 0;
  std::once_flag ended_;
  std::atomic<bool> ended_flag_{false};
};

}  // namespace graspd::server
