#pragma once
// Writes of a callback server stream that other threads produce (jobs and
// heartbeats to a bridge, progress to a Pick caller): one write in flight at a
// time, the rest queued in order, and Finish only after the queue drained
// (gRPC forbids Finish while a write is outstanding). Thread-safe.
// `Reactor` is a grpc::ServerBidiReactor or ServerWriteReactor.

#include <deque>
#include <mutex>
#include <optional>
#include <utility>

#include <grpcpp/grpcpp.h>

namespace graspd::server {

template <typename Reactor, typename Response>
class QueuedStreamWriter {
 public:
  explicit QueuedStreamWriter(Reactor* reactor) : reactor_(reactor) {}

  // False when dropped: Finish was requested or a write failed. True = queued
  // (not yet written: a later write failure drops it too).
  bool Send(Response response) {
    const Response* next = nullptr;
    {
      std::lock_guard lock(mu_);
      if (status_ || broken_) return false;
      queue_.push_back(std::move(response));
      if (writing_) return true;
      writing_ = true;
      next = &queue_.front();
    }
    reactor_->StartWrite(next);
    return true;
  }

  // Sends what is queued, then finishes with `status` (only the first call counts).
  void FinishAfterWrites(grpc::Status status) {
    {
      std::lock_guard lock(mu_);
      if (status_) return;
      status_ = std::move(status);
      if (writing_ && !broken_) return;
      finished_ = true;
    }
    reactor_->Finish(*status_);
  }

  // From the reactor's OnWriteDone.
  void WriteDone(bool ok) {
    const Response* next = nullptr;
    bool finish = false;
    {
      std::lock_guard lock(mu_);
      queue_.pop_front();
      if (!ok) {
        broken_ = true;
        queue_.clear();
      }
      if (!broken_ && !queue_.empty()) {
        next = &queue_.front();
      } else {
        writing_ = false;
        if (status_ && !finished_) finish = finished_ = true;
      }
    }
    if (next) reactor_->StartWrite(next);
    if (finish) reactor_->Finish(*status_);
  }

  bool broken() const {
    std::lock_guard lock(mu_);
    return broken_;
  }

 private:
  Reactor* reactor_;
  mutable std::mutex mu_;
  std::deque<Response> queue_;
  bool writing_ = false;
  bool broken_ = false;    // a write failed: the client is gone
  bool finished_ = false;  // Finish called
  std::optional<grpc::Status> status_;
};

}  // namespace graspd::server
