#pragma once
// One ReconstructCapture stream. On the gRPC thread each message is checked
// and collected as it arrives (capture_upload.h: order, limits, poses); a
// violation ends the call at once and drops everything received. At the end
// of the stream a complete capture goes to the planning pool
// (RESOURCE_EXHAUSTED when its queue is full), where the images are decoded
// (or the PLY parsed) and core ReconstructCapture runs with the server's depth
// planner, checking the deadline and cancellation between stages
// (DEADLINE_EXCEEDED / CANCELLED). A session for admission (server/limits):
// limits.session_idle_timeout_ms of client silence ends the upload and drops
// what it received. Deletes itself when gRPC is done with it.

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/capture_service.pb.h"
#include "server/calls/call_log.h"
#include "server/calls/service_context.h"
#include "server/capture/capture_upload.h"

namespace graspd::server {

class ReconstructCaptureReactor final
    : public grpc::ServerReadReactor<v1::ReconstructCaptureRequest> {
 public:
  ReconstructCaptureReactor(ServiceContext& service, grpc::CallbackServerContext* context,
                            v1::ReconstructCaptureResponse* response);

  void OnReadDone(bool ok) override;
  void OnCancel() override { cancelled_ = true; }
  void OnDone() override {
    ticket_.StopIdleWatch();
    delete this;
  }

 private:
  void EndOfStream();
  void RunOnWorker();
  // The capture's core input with its frames decoded or its cloud parsed.
  Result<CaptureInput> DecodeInput(const StopToken& stop);
  std::optional<ErrorCode> StopReason() const;
  void Reply(const grpc::Status& status);
  // The admission watchdog's idle callback.
  bool EndIdle(const Error& idle);

  ServiceContext& service_;
  grpc::CallbackServerContext* context_;
  v1::ReconstructCaptureResponse* response_;
  CallLog log_;
  v1::ReconstructCaptureRequest message_;
  CaptureUpload upload_;
  // The decoded frames' or cloud's bytes of limits.max_decoded_bytes_in_flight, until Reply.
  ByteReservation decoded_;
  std::atomic<bool> cancelled_{false};
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point stream_ended_;
  // Reads and the idle callback (another thread) take turns while the capture streams.
  std::mutex mu_;
  bool input_ended_ = false;  // under mu_
  bool replied_ = false;      // under mu_ until input_ended_
  AdmissionTicket ticket_;
};

}  // namespace graspd::server
