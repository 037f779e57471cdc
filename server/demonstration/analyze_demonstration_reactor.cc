#include "server/demonstration/analyze_demonstration_reactor.h"

#include <string>
#include <utility>

#include "server/demonstration/demonstration_request.h"
#include "server/demonstration/demonstration_response.h"
#include "server/request_id.h"
#include "server/status_mapping.h"

namespace graspd::server {
namespace {

// Messages read ahead of the strand; images are large, so keep it short.
constexpr std::size_t kMaxInbound = 4;

constexpr char kMethod[] = "/graspd.v1.DemonstrationService/AnalyzeDemonstration";

Error SetupFirst() {
  return Error{ErrorCode::kFailedPrecondition, "setup", "must be the first message"};
}

}  // namespace

AnalyzeDemonstrationReactor::AnalyzeDemonstrationReactor(ServiceContext& service,
                                                         const DemonstrationLimits& limits,
                                                         grpc::CallbackServerContext* context)
    : service_(service),
      limits_(limits),
      context_(context),
      log_(service.logger, kMethod, RequestIdFor(*context), context->peer()) {
  context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
  StartRead(&read_message_);
}

void AnalyzeDemonstrationReactor::OnReadDone(bool ok) {
  bool start_read = false;
  bool schedule = false;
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
      const bool finishing = read_message_.has_finish();
      inbound_.emplace_back(std::move(read_message_));
      read_message_.Clear();
      if (finishing) {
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
    StartRead(&read_message_);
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

void AnalyzeDemonstrationReactor::RunStrand() {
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
    if (resume_read) StartRead(&read_message_);
    Process(item);
  }
}

void AnalyzeDemonstrationReactor::Process(Inbound& item) {
  const bool end = !item.has_value() || item->has_finish();
  if (!end) {
    if (MaybeError e = Handle(*item)) Fail(ToGrpcStatus(*e));
    return;
  }
  if (!session_) return Fail(ToGrpcStatus(SetupFirst()));
  if (MaybeError e = Emit(session_->Finish())) return Fail(ToGrpcStatus(*e));
  const DemonstrationResult result = session_->Analysis();
  v1::AnalyzeDemonstrationResponse response;
  FillResult(result, session_->setup(), *response.mutable_result());
  Send(std::move(response));
  log_.Add({"frames", static_cast<std::int64_t>(result.frames)});
  std::lock_guard lock(mu_);
  if (!final_status_) final_status_ = grpc::Status::OK;
  input_done_ = true;
}

MaybeError AnalyzeDemonstrationReactor::Handle(v1::AnalyzeDemonstrationRequest& request) {
  using Request = v1::AnalyzeDemonstrationRequest;
  if (request.message_case() == Request::kSetup) {
    if (session_) return InvalidArgument("setup", "sent twice");
    Result<SessionSetup> setup = ConvertDemonstrationSetup(request.setup(), limits_);
    if (!setup.ok()) return setup.error();
    Result<DemonstrationSession> session =
        DemonstrationSession::Create(std::move(setup).value(), limits_);
    if (!session.ok()) return session.error();
    session_.emplace(std::move(session).value());
    log_.Add({"parts", static_cast<std::int64_t>(session_->setup().parts.size())});
    return std::nullopt;
  }
  if (request.message_case() == Request::MESSAGE_NOT_SET) {
    return InvalidArgument("message",
                           "one of setup, frame, glove_sample, object_poses, finish is required");
  }
  if (!session_) return SetupFirst();
  switch (request.message_case()) {
    case Request::kFrame: {
      const v1::Image& image = request.frame().image();
      if (image.encoding() != v1::IMAGE_ENCODING_UNSPECIFIED &&
          image.encoding() != v1::IMAGE_ENCODING_PNG &&
          image.encoding() != v1::IMAGE_ENCODING_JPEG) {
        return InvalidArgument("frame.image.encoding", "must be PNG or JPEG");
      }
      return Emit(session_->AddImage(request.frame().timestamp_s(), image.data()));
    }
    case Request::kGloveSample:
      return Emit(session_->AddGloveSample(request.glove_sample().timestamp_s(),
                                           ConvertFingertips(request.glove_sample())));
    case Request::kObjectPoses: {
      Result<ObjectPoseSet> poses =
          ConvertObjectPoses(request.object_poses(), session_->setup().parts);
      if (!poses.ok()) return poses.error();
      return Emit(session_->AddPoses(request.object_poses().timestamp_s(), std::move(poses->X_CP),
                                     poses->X_CG));
    }
    default:
      return InvalidArgument("message", "unexpected message");
  }
}

MaybeError AnalyzeDemonstrationReactor::Emit(Result<std::vector<ProcessedFrame>> frames) {
  if (!frames.ok()) return frames.error();
  for (const ProcessedFrame& frame : *frames) {
    v1::AnalyzeDemonstrationResponse response;
    FillProgress(frame, session_->setup(), *response.mutable_progress());
    Send(std::move(response));
  }
  return std::nullopt;
}

void AnalyzeDemonstrationReactor::Send(v1::AnalyzeDemonstrationResponse response) {
  const v1::AnalyzeDemonstrationResponse* next = nullptr;
  {
    std::lock_guard lock(mu_);
    if (final_status_) return;
    outbound_.push_back(std::move(response));
    if (writing_) return;
    writing_ = true;
    next = &outbound_.front();  // deque elements stay put while others are appended
  }
  StartWrite(next);
}

void AnalyzeDemonstrationReactor::OnWriteDone(bool ok) {
  const v1::AnalyzeDemonstrationResponse* next = nullptr;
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
  if (next != nullptr) StartWrite(next);
  if (finish) FinishNow();
}

void AnalyzeDemonstrationReactor::OnCancel() {
  bool finish = false;
  {
    std::lock_guard lock(mu_);
    if (!final_status_) final_status_ = grpc::Status(grpc::StatusCode::CANCELLED, "cancelled");
    inbound_.clear();
    finish = TakeFinishLocked();
  }
  if (finish) FinishNow();
}

void AnalyzeDemonstrationReactor::Fail(const grpc::Status& status) {
  std::lock_guard lock(mu_);
  if (!final_status_) final_status_ = status;
  inbound_.clear();
  // Responses not yet on the wire are dropped; the one being written completes.
  while (outbound_.size() > (writing_ ? 1u : 0u)) outbound_.pop_back();
}

bool AnalyzeDemonstrationReactor::TakeFinishLocked() {
  if (!final_status_ || finish_called_ || strand_scheduled_ || writing_ || calls_in_flight_ > 0) {
    return false;
  }
  finish_called_ = true;
  return true;
}

void AnalyzeDemonstrationReactor::FinishNow() {
  // finish_called_ is set: nothing writes final_status_ any more.
  const grpc::Status status = *final_status_;
  log_.Finish(status);
  Finish(status);  // `this` may be deleted from here on
}

}  // namespace graspd::server
