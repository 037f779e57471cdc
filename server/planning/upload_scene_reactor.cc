#include "server/planning/upload_scene_reactor.h"

#include <memory>

#include "core/io/cloud_file.h"
#include "server/calls/request_id.h"
#include "server/conversion/scene_decoding.h"
#include "server/conversion/status_mapping.h"
#include "server/security/client_identity.h"

namespace graspd::server {

MaybeError ValidateSceneName(const std::string& name) {
  if (name.empty() || name.size() > 128) {
    return InvalidArgument("header.scene_name", "must be 1 to 128 characters");
  }
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return InvalidArgument("header.scene_name", "only [A-Za-z0-9_.-] are allowed");
  }
  return std::nullopt;
}

UploadSceneReactor::UploadSceneReactor(ServiceContext& service,
                                       grpc::CallbackServerContext* context,
                                       v1::UploadSceneResponse* response)
    : service_(service),
      context_(context),
      response_(response),
      log_(service.logger, "/graspd.v1.GraspPlanningService/UploadScene", RequestIdFor(*context),
           context->peer()) {
  context_->AddTrailingMetadata(kRequestIdKey, log_.request_id());
  Result<AdmissionTicket> ticket = service_.AdmitSession(
      *context_, "UploadScene", [this](const Error& idle) { return EndIdle(idle); });
  if (!ticket.ok()) {
    Reply(ToGrpcStatus(ticket.error()));
    return;
  }
  ticket_ = std::move(ticket).value();
  StartRead(&message_);
}

void UploadSceneReactor::OnReadDone(bool ok) {
  std::unique_lock lock(mu_);
  if (replied_) return;  // the idle callback ended the call
  if (!ok) {             // the client finished writing, or the call broke
    input_ended_ = true;
    lock.unlock();
    EndOfStream();
    return;
  }
  ticket_.Touch();
  if (MaybeError e = Consume(message_)) {
    Reply(ToGrpcStatus(*e));
    return;
  }
  StartRead(&message_);
}

bool UploadSceneReactor::EndIdle(const Error& idle) {
  std::lock_guard lock(mu_);
  if (!input_ended_ && !replied_) Reply(ToGrpcStatus(idle));
  return true;
}

MaybeError UploadSceneReactor::Consume(v1::UploadSceneRequest& message) {
  if (message.part_case() == v1::UploadSceneRequest::kHeader) {
    if (header_) return InvalidArgument("header", "sent twice");
    return BeginUpload(message.header());
  }
  if (!header_) return InvalidArgument("header", "must be the first message");
  if (message.part_case() != v1::UploadSceneRequest::kChunk) {
    return InvalidArgument("part", "one of header, chunk is required");
  }
  const std::string& chunk = message.chunk();
  const auto limit = static_cast<std::size_t>(service_.config.upload_chunk_max_bytes);
  if (chunk.size() > limit) {
    return InvalidArgument("chunk", std::to_string(chunk.size()) + " bytes exceed the " +
                                        std::to_string(limit) + "-byte chunk limit");
  }
  const std::uint64_t declared = header_->total_size_bytes();
  if (bytes_.size() + chunk.size() > declared) {
    return InvalidArgument(
        "chunk", "received " + std::to_string(bytes_.size() + chunk.size()) +
                     " bytes, more than header.total_size_bytes = " + std::to_string(declared));
  }
  bytes_.append(chunk);
  return std::nullopt;
}

MaybeError UploadSceneReactor::BeginUpload(const v1::UploadSceneHeader& header) {
  header_ = header;
  if (header_->scene_name().empty()) header_->set_scene_name("scene-" + GenerateRequestId());
  if (MaybeError e = ValidateSceneName(header_->scene_name())) return e;
  const std::uint64_t declared = header_->total_size_bytes();
  const auto max_bytes = static_cast<std::uint64_t>(service_.config.scene_store.max_scene_bytes);
  if (declared == 0) return InvalidArgument("header.total_size_bytes", "must be positive");
  if (declared > max_bytes) {
    return Error{ErrorCode::kResourceExhausted, "header.total_size_bytes",
                 std::to_string(declared) + " bytes exceed the " + std::to_string(max_bytes) +
                     "-byte scene limit"};
  }
  Result<CloudFileFormat> format = ResolveCloudFileFormat(header_->format(), "", "header.format");
  if (!format.ok()) return format.error();
  // The scene belongs to this client: another one can neither see nor replace it.
  Result<SceneStore::Reservation> reservation = service_.scenes.Reserve(
      ClientIdentity(*context_), header_->scene_name(), static_cast<std::int64_t>(declared));
  if (!reservation.ok()) return reservation.error();
  reservation_.emplace(std::move(reservation).value());
  bytes_.reserve(static_cast<std::size_t>(declared));
  log_.Add({"scene_name", header_->scene_name()});
  return std::nullopt;
}

void UploadSceneReactor::EndOfStream() {
  if (context_->IsCancelled()) {
    Reply(grpc::Status(grpc::StatusCode::CANCELLED, "upload cancelled; nothing was stored"));
    return;
  }
  if (!header_) {
    Reply(ToGrpcStatus(InvalidArgument("header", "must be the first message")));
    return;
  }
  if (bytes_.size() != header_->total_size_bytes()) {
    Reply(ToGrpcStatus(InvalidArgument("chunk", "upload ended after " +
                                                    std::to_string(bytes_.size()) + " of " +
                                                    std::to_string(header_->total_size_bytes()) +
                                                    " declared bytes; nothing was stored")));
    return;
  }
  // Parsing is CPU work: it goes through the same admission control as planning.
  if (!service_.pool.TrySubmit([this] { ParseAndCommit(); })) {
    Reply(grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        "planning queue full (capacity " + std::to_string(service_.pool.queue_capacity()) + ")"));
  }
}

void UploadSceneReactor::ParseAndCommit() {
  Result<CloudFileFormat> format =
      ResolveCloudFileFormat(header_->format(), bytes_, "header.format");
  if (!format.ok()) return Reply(ToGrpcStatus(format.error()));
  ByteReservation decoded;  // of limits.max_decoded_bytes_in_flight, until committed
  Result<PointCloud> cloud =
      ReadCloudFile(bytes_, *format, "chunk", service_.DecodeLimitsFor(decoded));
  if (!cloud.ok()) return Reply(ToGrpcStatus(cloud.error()));
  if (cloud->empty()) {
    return Reply(ToGrpcStatus(InvalidArgument("chunk", "the file holds no points")));
  }
  if (!header_->frame_id().empty()) cloud->frame_id = header_->frame_id();
  const auto num_points = static_cast<std::uint32_t>(cloud->size());
  bytes_ = std::string();  // the parsed cloud replaces the raw bytes
  MaybeError committed =
      reservation_->Commit(std::make_shared<const PointCloud>(std::move(cloud).value()));
  if (committed) return Reply(ToGrpcStatus(*committed));
  response_->set_scene_name(header_->scene_name());
  response_->set_size_bytes(header_->total_size_bytes());
  response_->set_num_points(num_points);
  log_.Add({"size_bytes", static_cast<std::int64_t>(header_->total_size_bytes())});
  log_.Add({"num_points", static_cast<std::int64_t>(num_points)});
  Reply(grpc::Status::OK);
}

void UploadSceneReactor::Reply(const grpc::Status& status) {
  // Release an unfinished upload's bytes and the admission before the caller
  // hears the outcome.
  replied_ = true;
  reservation_.reset();
  bytes_ = std::string();
  ticket_.reset();
  log_.Finish(status);
  Finish(status);  // `this` may be deleted from here on
}

}  // namespace graspd::server
