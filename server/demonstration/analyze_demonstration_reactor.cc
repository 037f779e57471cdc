#include "server/demonstration/analyze_demonstration_reactor.h"

#include <string>
#include <utility>

#include "server/demonstration/demonstration_request.h"
#include "server/demonstration/demonstration_response.h"

namespace graspd::server {
namespace {

constexpr char kMethod[] = "/graspd.v1.DemonstrationService/AnalyzeDemonstration";

Error SetupFirst() {
  return Error{ErrorCode::kFailedPrecondition, "setup", "must be the first message"};
}

}  // namespace

AnalyzeDemonstrationReactor::AnalyzeDemonstrationReactor(ServiceContext& service,
                                                         const DemonstrationLimits& limits,
                                                         grpc::CallbackServerContext* context)
    : StrandStreamReactor(service, context, kMethod), limits_(limits) {}

MaybeError AnalyzeDemonstrationReactor::End() {
  if (!session_) return SetupFirst();
  if (MaybeError e = Emit(session_->Finish())) return e;
  const DemonstrationResult result = session_->Analysis();
  v1::AnalyzeDemonstrationResponse response;
  FillResult(result, session_->setup(), *response.mutable_result());
  Send(std::move(response));
  log().Add({"frames", static_cast<std::int64_t>(result.frames)});
  return std::nullopt;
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
    log().Add({"parts", static_cast<std::int64_t>(session_->setup().parts.size())});
    return std::nullopt;
  }
  if (request.message_case() == Request::MESSAGE_NOT_SET) {
    return InvalidArgument("message",
                           "one of setup, frame, glove_sample, object_poses, finish is required");
  }
  if (!session_) return SetupFirst();
  switch (request.message_case()) {
    case Request::kFinish:
      return std::nullopt;  // End() answers it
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

}  // namespace graspd::server
