#pragma once
// The machinery every graspd bidi stream shares (AnalyzeDemonstration,
// BuildObjectModel, TrackGrasp). gRPC callback threads only move messages:
// reads go into a short inbound queue (reading pauses while it is full, so a
// fast client cannot pile up images), and one task at a time on the planning
// pool — the stream's strand — calls the subclass's Handle for each message,
// which may Send responses; writes go out one at a time. The stream ends OK
// after the client half-closes (or sends a message IsFinal accepts) and End()
// succeeds, or at the first error with its status. Pool full →
// RESOURCE_EXHAUSTED; a client that stops reading or cancels ends it
// CANCELLED. Admission (server/limits): the stream is a session of the
// method's kind (limits.max_sessions, limits.max_in_flight_per_client), and a
// client silent for limits.session_idle_timeout_ms while the server has nothing
// of its in hand ends it DEADLINE_EXCEEDED. Deletes itself when gRPC is done
// with it.
//
// Subclasses: Handle and End run on the strand only (never concurrently), so
// session state they touch needs no lock.

#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <grpcpp/grpcpp.h>

#include "server/calls/call_log.h"
#include "server/calls/request_id.h"
#include "server/calls/service_context.h"
#include "server/conversion/status_mapping.h"

namespace graspd::server {

template <typename Request, typename Response>
class StrandStreamReactor : public grpc::ServerBidiReactor<Request, Response> {
 public:
  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override {
    ticket_.StopIdleWatch();
    delete this;
  }

 protected:
  StrandStreamReactor(ServiceContext& service, grpc::CallbackServerContext* context,
                      const char* method)
      : service_(service),
        context_(context),
        log_(service.logger, method, RequestIdFor(*context), context->peer()) {
    context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
    const std::string kind = std::string(method).substr(std::string(method).rfind('/') + 1);
    Result<AdmissionTicket> ticket =
        service_.AdmitSession(*context_, kind, [this](const Error& idle) { return EndIdle(idle); });
    if (!ticket.ok()) {
      final_status_ = ToGrpcStatus(ticket.error());
      finish_called_ = true;
      FinishNow();
      return;
    }
    ticket_ = std::move(ticket).value();
    this->StartRead(&read_message_);
  }
  ~StrandStreamReactor() override = default;

  // One message from the client; an error ends the stream with its status.
  virtual MaybeError Handle(Request& request) = 0;
  // The client's input ended; an error ends the stream with it, else OK.
  virtual MaybeError End() { return std::nullopt; }
  // Whether `request` is the last one (it is handled, then End runs).
  virtual bool IsFinal(const Request& /*request*/) const { return false; }

  // Queues a response (dropped once the stream is ending).
  void Send(Response response);
  CallLog& log() { return log_; }
  ServiceContext& service() { return service_; }
  grpc::CallbackServerContext* context() { return context_; }

 private:
  // Messages read ahead of the strand; images are large, so keep it short.
  static constexpr std::size_t kMaxInbound = 4;
  // An inbound item: a request, or nullopt for the end of the client's stream.
  using Inbound = std::optional<Request>;

  void RunStrand();
  void Process(Inbound& item);
  void Fail(const grpc::Status& status);
  // The admission watchdog's idle callback (CallAdmission::AdmitSession).
  bool EndIdle(const Error& idle);
  // Called with mu_ held: true when Finish may be called now (and marks it called).
  bool TakeFinishLocked();
  void FinishNow();

  ServiceContext& service_;
  grpc::CallbackServerContext* context_;
  CallLog log_;

  std::mutex mu_;
  Request read_message_;
  std::deque<Inbound> inbound_;
  bool read_paused_ = false;       // no read outstanding because inbound_ is full
  bool input_done_ = false;        // no more reads will be started
  bool strand_scheduled_ = false;  // a task is queued or running
  std::deque<Response> outbound_;
  bool writing_ = false;
  int calls_in_flight_ = 0;  // threads about to call StartRead/StartWrite
  std::optional<grpc::Status> final_status_;
  bool finish_called_ = false;
  AdmissionTicket ticket_;
};

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::OnReadDone(bool ok) {
  bool start_read = false;
  bool schedule = false;
  if (ok) ticket_.Touch();
  {
    std::lock_guard lock(mu_);
    if (final_status_) {
      input_done_ = true;
      return;
    }
    if (!ok) {
      input_done_ = true;
      inbound_.emplace_back(std::nullopt);
    } else {
      const bool final = IsFinal(read_message_);
      inbound_.emplace_back(std::move(read_message_));
      read_message_.Clear();
      if (final) {
        input_done_ = true;
      } else if (inbound_.size() < kMaxInbound) {
        start_read = true;
        ++calls_in_flight_;
      } else {
        read_paused_ = true;
      }
    }
    if (!strand_scheduled_) schedule = strand_scheduled_ = true;
  }
  if (start_read) {
    this->StartRead(&read_message_);
    std::optional<grpc::Status> finish;
    {
      std::lock_guard lock(mu_);
      --calls_in_flight_;
      if (TakeFinishLocked()) finish = final_status_;
    }
    if (finish) FinishNow();
  }
  if (!schedule) return;
  if (!service_.pool.TrySubmit([this] { RunStrand(); })) {
    bool finish = false;
    {
      std::lock_guard lock(mu_);
      strand_scheduled_ = false;
      if (!final_status_) {
        final_status_ = grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                                     "planning queue full (capacity " +
                                         std::to_string(service_.pool.queue_capacity()) + ")");
      }
      inbound_.clear();
      finish = TakeFinishLocked();
    }
    if (finish) FinishNow();
  }
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::RunStrand() {
  for (;;) {
    Inbound item;
    bool resume_read = false;
    bool stop = false;
    bool finish = false;
    {
      std::lock_guard lock(mu_);
      if (final_status_ || inbound_.empty()) {
        strand_scheduled_ = false;
        finish = TakeFinishLocked();
        stop = true;
      } else {
        item = std::move(inbound_.front());
        inbound_.pop_front();
        if (read_paused_ && !input_done_) {
          read_paused_ = false;
          resume_read = true;
        }
      }
    }
    if (stop) {
      if (finish) FinishNow();
      return;
    }
    // While the strand is scheduled Finish cannot be called, so the read is safe.
    if (resume_read) this->StartRead(&read_message_);
    Process(item);
    ticket_.Touch();  // idleness counts from when the server is done with the input
  }
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::Process(Inbound& item) {
  if (item.has_value()) {
    if (MaybeError e = Handle(*item)) return Fail(ToGrpcStatus(*e));
    if (!IsFinal(*item)) return;
  }
  if (MaybeError e = End()) return Fail(ToGrpcStatus(*e));
  std::lock_guard lock(mu_);
  if (!final_status_) final_status_ = grpc::Status::OK;
  input_done_ = true;
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::Send(Response response) {
  const Response* next = nullptr;
  {
    std::lock_guard lock(mu_);
    if (final_status_) return;
    outbound_.push_back(std::move(response));
    if (writing_) return;
    writing_ = true;
    next = &outbound_.front();  // deque elements stay put while others are appended
  }
  this->StartWrite(next);
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::OnWriteDone(bool ok) {
  const Response* next = nullptr;
  bool finish = false;
  {
    std::lock_guard lock(mu_);
    outbound_.pop_front();
    if (!ok) {
      if (!final_status_) {
        final_status_ = grpc::Status(grpc::StatusCode::CANCELLED, "the client stopped reading");
      }
      outbound_.clear();
      inbound_.clear();
    }
    if (!outbound_.empty()) {
      next = &outbound_.front();
    } else {
      writing_ = false;
      finish = TakeFinishLocked();
    }
  }
  if (next != nullptr) this->StartWrite(next);
  if (finish) FinishNow();
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::OnCancel() {
  bool finish = false;
  {
    std::lock_guard lock(mu_);
    if (!final_status_) final_status_ = grpc::Status(grpc::StatusCode::CANCELLED, "cancelled");
    inbound_.clear();
    finish = TakeFinishLocked();
  }
  if (finish) FinishNow();
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::Fail(const grpc::Status& status) {
  std::lock_guard lock(mu_);
  if (!final_status_) final_status_ = status;
  inbound_.clear();
  // Responses not yet on the wire are dropped; the one being written completes.
  while (outbound_.size() > (writing_ ? 1u : 0u)) outbound_.pop_back();
}

template <typename Request, typename Response>
bool StrandStreamReactor<Request, Response>::EndIdle(const Error& idle) {
  bool finish = false;
  {
    std::lock_guard lock(mu_);
    if (final_status_ || input_done_) return true;    // ending anyway
    if (strand_scheduled_ || writing_) return false;  // the server is busy, not the client
    final_status_ = ToGrpcStatus(idle);
    inbound_.clear();
    finish = TakeFinishLocked();
  }
  if (finish) FinishNow();
  return true;
}

template <typename Request, typename Response>
bool StrandStreamReactor<Request, Response>::TakeFinishLocked() {
  if (!final_status_ || finish_called_ || strand_scheduled_ || writing_ || calls_in_flight_ > 0) {
    return false;
  }
  finish_called_ = true;
  return true;
}

template <typename Request, typename Response>
void StrandStreamReactor<Request, Response>::FinishNow() {
  // finish_called_ is set: nothing writes final_status_ any more.
  const grpc::Status status = *final_status_;
  ticket_.reset();  // before the client hears the outcome, so its next call is admitted
  log_.Finish(status);
  this->Finish(status);  // `this` may be deleted from here on
}

}  // namespace graspd::server
