#include "server/demonstration/demonstration_stream.h"

#include <utility>

#include "server/demonstration/demonstration_request.h"
#include "server/demonstration/demonstration_response.h"

namespace graspd::server {
namespace {

Error SetupFirst() {
  return Error{ErrorCode::kFailedPrecondition, "setup", "must be the first message"};
}

}  // namespace

MaybeError DemonstrationStream::Handle(const v1::AnalyzeDemonstrationRequest& request,
                                       const Sink& send) {
  using Request = v1::AnalyzeDemonstrationRequest;
  if (request.message_case() == Request::kSetup) {
    if (session_) return InvalidArgument("setup", "sent twice");
    Result<SessionSetup> setup = ConvertDemonstrationSetup(request.setup(), limits_);
    if (!setup.ok()) return setup.error();
    Result<DemonstrationSession> session =
        DemonstrationSession::Create(std::move(setup).value(), limits_);
    if (!session.ok()) return session.error();
    session_.emplace(std::move(session).value());
    return std::nullopt;
  }
  if (request.message_case() == Request::MESSAGE_NOT_SET) {
    return InvalidArgument("message",
                           "one of setup, frame, glove_sample, object_poses, finish is required");
  }
  if (!session_) return SetupFirst();
  switch (request.message_case()) {
    case Request::kFinish:
      return std::nullopt;
    case Request::kFrame: {
      const v1::Image& image = request.frame().image();
      if (image.encoding() != v1::IMAGE_ENCODING_UNSPECIFIED &&
          image.encoding() != v1::IMAGE_ENCODING_PNG &&
          image.encoding() != v1::IMAGE_ENCODING_JPEG) {
        return InvalidArgument("frame.image.encoding", "must be PNG or JPEG");
      }
      if (MaybeError e = CheckEncodedImagePixels(image.data(), frame_limits_, "frame.image.data")) {
        return e;
      }
      return Emit(session_->AddImage(request.frame().timestamp_s(), image.data()), send);
    }
    case Request::kGloveSample:
      return Emit(session_->AddGloveSample(request.glove_sample().timestamp_s(),
                                           ConvertFingertips(request.glove_sample())),
                  send);
    case Request::kObjectPoses: {
      Result<ObjectPoseSet> poses =
          ConvertObjectPoses(request.object_poses(), session_->setup().parts);
      if (!poses.ok()) return poses.error();
      return Emit(session_->AddPoses(request.object_poses().timestamp_s(), std::move(poses->X_CP),
                                     poses->X_CG),
                  send);
    }
    default:
      return InvalidArgument("message", "unexpected message");
  }
}

MaybeError DemonstrationStream::End(const Sink& send) {
  if (!session_) return SetupFirst();
  if (MaybeError e = Emit(session_->Finish(), send)) return e;
  v1::AnalyzeDemonstrationResponse response;
  FillResult(session_->Analysis(), session_->setup(), *response.mutable_result());
  send(std::move(response));
  return std::nullopt;
}

MaybeError DemonstrationStream::Emit(Result<std::vector<ProcessedFrame>> frames,
                                     const Sink& send) const {
  if (!frames.ok()) return frames.error();
  for (const ProcessedFrame& frame : *frames) {
    v1::AnalyzeDemonstrationResponse response;
    FillProgress(frame, session_->setup(), *response.mutable_progress());
    send(std::move(response));
  }
  return std::nullopt;
}

}  // namespace graspd::server
