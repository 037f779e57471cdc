#pragma once
// One AnalyzeDemonstration stream. gRPC callback threads only move messages:
// reads go into a short inbound queue (reading pauses while it is full, so a
// fast client cannot pile up images), and one task at a time on the planning
// pool — the session's strand — converts the set-up, decodes and detects
// frames, feeds the session and queues the responses; writes go out one at a
// time. The stream ends after `finish` (or a half-close) with the result and
// OK, or at the first error with its status. Pool full → RESOURCE_EXHAUSTED.
// Deletes itself when gRPC is done with it.

#include <deque>
#include <mutex>
#include <optional>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/demonstration_service.pb.h"
#include "server/call_log.h"
#include "server/demonstration/demonstration_limits.h"
#include "server/demonstration/demonstration_session.h"
#include "server/service_context.h"

namespace graspd::server {

class AnalyzeDemonstrationReactor final
    : public grpc::ServerBidiReactor<v1::AnalyzeDemonstrationRequest,
                                     v1::AnalyzeDemonstrationResponse> {
 public:
  AnalyzeDemonstrationReactor(ServiceContext& service, const DemonstrationLimits& limits,
                              grpc::CallbackServerContext* context);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override { delete this; }

 private:
  // An inbound item: a request, or nullopt for the end of the client's stream.
  using Inbound = std::optional<v1::AnalyzeDemonstrationRequest>;

  void RunStrand();
  // Handles one item; an error or the end sets final_status_.
  void Process(Inbound& item);
  MaybeError Handle(v1::AnalyzeDemonstrationRequest& request);
  MaybeError Emit(Result<std::vector<ProcessedFrame>> frames);
  void Send(v1::AnalyzeDemonstrationResponse response);
  void Fail(const grpc::Status& status);
  // Called with mu_ held: true when Finish may be called now (and marks it called).
  bool TakeFinishLocked();
  void FinishNow();

  ServiceContext& service_;
  const DemonstrationLimits limits_;
  grpc::CallbackServerContext* context_;
  CallLog log_;

  // Strand-only state (touched by the one running task).
  std::optional<DemonstrationSession> session_;

  std::mutex mu_;
  v1::AnalyzeDemonstrationRequest read_message_;
  std::deque<Inbound> inbound_;
  bool read_paused_ = false;       // no read outstanding because inbound_ is full
  bool input_done_ = false;        // no more reads will be started
  bool strand_scheduled_ = false;  // a task is queued or running
  std::deque<v1::AnalyzeDemonstrationResponse> outbound_;
  bool writing_ = false;
  int calls_in_flight_ = 0;  // threads about to call StartRead/StartWrite
  std::optional<grpc::Status> final_status_;
  bool finish_called_ = false;
};

}  // namespace graspd::server
