#include "server/capture/reconstruct_capture_reactor.h"

#include <utility>

#include "core/common/stage_timing.h"
#include "core/io/cloud_file.h"
#include "server/calls/request_id.h"
#include "server/capture/capture_frame_decoding.h"
#include "server/capture/capture_response.h"
#include "server/conversion/status_mapping.h"

namespace graspd::server {

ReconstructCaptureReactor::ReconstructCaptureReactor(ServiceContext& service,
                                                     grpc::CallbackServerContext* context,
                                                     v1::ReconstructCaptureResponse* response)
    : service_(service),
      context_(context),
      response_(response),
      log_(service.logger, "/graspd.v1.CaptureService/ReconstructCapture", RequestIdFor(*context),
           context->peer()),
      upload_(service.config, service.capture_budget),
      started_(std::chrono::steady_clock::now()) {
  context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
  Result<AdmissionTicket> ticket = service_.AdmitSession(
      *context_, "ReconstructCapture", [this](const Error& idle) { return EndIdle(idle); });
  if (!ticket.ok()) {
    Reply(ToGrpcStatus(ticket.error()));
    return;
  }
  ticket_ = std::move(ticket).value();
  StartRead(&message_);
}

void ReconstructCaptureReactor::OnReadDone(bool ok) {
  std::unique_lock lock(mu_);
  if (replied_) return;  // the idle callback ended the call
  if (!ok) {             // the client finished writing, or the call broke
    input_ended_ = true;
    lock.unlock();
    EndOfStream();
    return;
  }
  ticket_.Touch();
  if (MaybeError e = upload_.Consume(message_)) {
    Reply(ToGrpcStatus(*e));
    return;
  }
  StartRead(&message_);
}

void ReconstructCaptureReactor::EndOfStream() {
  stream_ended_ = std::chrono::steady_clock::now();
  if (cancelled_.load() || context_->IsCancelled()) {
    Reply(grpc::Status(grpc::StatusCode::CANCELLED, "capture cancelled; nothing was kept"));
    return;
  }
  if (MaybeError e = upload_.CheckComplete()) {
    Reply(ToGrpcStatus(*e));
    return;
  }
  // Decoding and reconstruction are CPU work: the same admission control as planning.
  if (!service_.pool.TrySubmit([this] { RunOnWorker(); })) {
    Reply(grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        "planning queue full (capacity " + std::to_string(service_.pool.queue_capacity()) + ")"));
  }
}

std::optional<ErrorCode> ReconstructCaptureReactor::StopReason() const {
  if (std::chrono::system_clock::now() >= context_->deadline()) {
    return ErrorCode::kDeadlineExceeded;
  }
  if (cancelled_.load() || context_->IsCancelled()) return ErrorCode::kCancelled;
  return std::nullopt;
}

Result<CaptureInput> ReconstructCaptureReactor::DecodeInput(const StopToken& stop) {
  const CaptureSettings& settings = *upload_.settings();
  CaptureInput input = settings.input;
  if (settings.is_cloud()) {
    Result<PointCloud> cloud =
        ReadPly(upload_.cloud_bytes(), "cloud", service_.DecodeLimitsFor(decoded_));
    upload_.Clear();
    if (!cloud.ok()) return cloud.error();
    if (settings.meters_per_unit != 1.0) {
      const auto scale = static_cast<float>(settings.meters_per_unit);
      for (Eigen::Vector3f& p : cloud->points) p *= scale;
    }
    cloud->frame_id = input.frame_id;
    input.cloud_W = std::move(cloud).value();
    return input;
  }
  // Every frame decodes to the camera's size: RGB (3 bytes a pixel) and metres of depth (4).
  const PinholeIntrinsics& k = input.camera.intrinsics;
  std::uint64_t decoded_bytes = 0;
  for (const PendingCaptureFrame& f : upload_.frames()) {
    decoded_bytes += std::uint64_t{k.width_px} * k.height_px * (f.depth ? 7 : 3);
  }
  if (MaybeError e = AdmitDecode(decoded_bytes, service_.DecodeLimitsFor(decoded_))) {
    upload_.Clear();
    return *e;
  }
  Result<std::vector<CaptureFrame>> frames =
      DecodeCaptureFrames(upload_.frames(), input.camera, stop);
  upload_.Clear();
  if (!frames.ok()) return frames.error();
  input.frames = std::move(frames).value();
  return input;
}

void ReconstructCaptureReactor::RunOnWorker() {
  const auto worker_start = std::chrono::steady_clock::now();
  const double queue_ms =
      std::chrono::duration<double, std::milli>(worker_start - stream_ended_).count();
  const StopToken stop([this] { return StopReason(); });
  const CaptureSettings& settings = *upload_.settings();
  const std::uint64_t received_bytes =
      settings.is_cloud() ? settings.cloud_size_bytes : upload_.held_bytes();
  log_.Add({"frames", static_cast<std::int64_t>(settings.frame_count)});
  log_.Add({"received_bytes", static_cast<std::int64_t>(received_bytes)});

  Result<CaptureInput> input = DecodeInput(stop);
  if (!input.ok()) return Reply(ToGrpcStatus(input.error()));
  const double decode_ms = MillisecondsSince(worker_start);

  const DepthGraspPlanner* planner = &service_.models->depth_planner();
  Result<CaptureResult> result = ReconstructCapture(*input, settings.options, planner, stop);
  if (!result.ok()) return Reply(ToGrpcStatus(result.error()));

  AddCaptureTiming("receive",
                   std::chrono::duration<double, std::milli>(stream_ended_ - started_).count(),
                   *response_);
  AddCaptureTiming("queue_wait", queue_ms, *response_);
  AddCaptureTiming(settings.is_cloud() ? "parse_cloud" : "decode_images", decode_ms, *response_);
  // The answer may use at most what a message may carry, less room for the rest.
  const auto message_limit = static_cast<std::uint64_t>(service_.config.max_message_bytes);
  const std::uint64_t cloud_room = message_limit > (2u << 20) ? message_limit - (2u << 20) : 0;
  FillCaptureResponse(*result, input->frame_id, cloud_room, *response_);
  AddCaptureTiming("server_total", MillisecondsSince(worker_start), *response_);
  log_.Add({"num_points", static_cast<std::int64_t>(result->object_W.size())});
  log_.Add({"grasps", static_cast<std::int64_t>(result->grasps_W.size())});
  Reply(grpc::Status::OK);
}

bool ReconstructCaptureReactor::EndIdle(const Error& idle) {
  std::lock_guard lock(mu_);
  if (!input_ended_ && !replied_) Reply(ToGrpcStatus(idle));
  return true;
}

void ReconstructCaptureReactor::Reply(const grpc::Status& status) {
  replied_ = true;
  upload_.Clear();   // an unfinished or failed capture keeps nothing
  decoded_.reset();  // RunOnWorker drops the decoded input right after
  ticket_.reset();   // before the client hears the outcome, so its next call is admitted
  log_.Finish(status);
  Finish(status);  // `this` may be deleted from here on
}

}  // namespace graspd::server
