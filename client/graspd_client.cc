#include "client/graspd_client.h"

#include <algorithm>
#include <utility>

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "client/call_context.h"
#include "client/channel_credentials.h"
#include "client/health_check.h"

namespace graspd::client {

namespace v1 = graspd::v1;

const char* ServingStatusName(ServingStatus status) {
  switch (status) {
    case ServingStatus::kServing:
      return "SERVING";
    case ServingStatus::kNotServing:
      return "NOT_SERVING";
    case ServingStatus::kServiceUnknown:
      return "SERVICE_UNKNOWN";
    case ServingStatus::kUnknown:
      break;
  }
  return "UNKNOWN";
}

std::shared_ptr<grpc::Channel> CreateClientChannel(const ClientOptions& options) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(options.max_message_bytes);
  args.SetMaxSendMessageSize(options.max_message_bytes);
  // graspd binds a connection to the first token on it (docs/security.md): a
  // channel with a token gets its own connection, never one shared with a
  // channel of this process that carries another token.
  if (options.exclusive_connection || !options.token.empty()) {
    args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  }
  // pick_first would pin every call to the first address of a dns:/// target.
  args.SetLoadBalancingPolicyName("round_robin");
  if (options.tls.enabled && !options.tls.server_name.empty()) {
    args.SetSslTargetNameOverride(options.tls.server_name);
  }
  // Unreadable TLS files, or a token that would go out in plaintext to the
  // network: null credentials make a channel whose every call fails (never a
  // silent fallback to plaintext); callers report MakeChannelCredentials' or
  // TokenTransportProblem's error first.
  if (!TokenTransportProblem(options.address, options.tls, options.token).empty()) {
    return grpc::CreateCustomChannel(options.address, nullptr, args);
  }
  return grpc::CreateCustomChannel(options.address, MakeChannelCredentials(options.tls).credentials,
                                   args);
}

GraspdClient::GraspdClient(ClientOptions options)
    : GraspdClient(CreateClientChannel(options), options) {}

GraspdClient::GraspdClient(std::shared_ptr<grpc::Channel> channel, ClientOptions options)
    : options_(std::move(options)),
      channel_(std::move(channel)),
      stub_(v1::GraspPlanningService::NewStub(channel_)),
      capture_stub_(v1::CaptureService::NewStub(channel_)) {}

grpc::Status GraspdClient::Health(ServingStatus* status, const CallOptions& call,
                                  const std::string& service) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  return CheckHealth(channel_, context, service, status);
}

grpc::Status GraspdClient::PlanGrasps(const v1::PlanGraspsRequest& request,
                                      v1::PlanGraspsResponse* response, const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  return stub_->PlanGrasps(&context, request, response);
}

grpc::Status GraspdClient::DeleteScene(const std::string& scene_name,
                                       v1::DeleteSceneResponse* response, const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  v1::DeleteSceneRequest request;
  request.set_scene_name(scene_name);
  return stub_->DeleteScene(&context, request, response);
}

grpc::Status GraspdClient::UploadScene(const std::string& scene_name, std::string_view bytes,
                                       v1::CloudFileFormat format, const UploadProgress& progress,
                                       v1::UploadSceneResponse* response, const CallOptions& call,
                                       const std::string& frame_id) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  std::unique_ptr<grpc::ClientWriter<v1::UploadSceneRequest>> writer =
      stub_->UploadScene(&context, response);
  v1::UploadSceneRequest header;
  header.mutable_header()->set_scene_name(scene_name);
  header.mutable_header()->set_format(format);
  header.mutable_header()->set_total_size_bytes(bytes.size());
  header.mutable_header()->set_frame_id(frame_id);
  // A failed Write means the server ended the call; Finish() says why.
  bool open = writer->Write(header);
  std::size_t sent = 0;
  while (open && sent < bytes.size()) {
    const std::size_t n = std::min(kUploadChunkBytes, bytes.size() - sent);
    v1::UploadSceneRequest chunk;
    chunk.set_chunk(std::string(bytes.substr(sent, n)));
    open = writer->Write(chunk);
    if (open) {
      sent += n;
      if (progress) progress(sent, bytes.size());
    }
  }
  if (open) writer->WritesDone();
  return writer->Finish();
}

namespace {

// Writes `bytes` as chunk messages; false once the server ended the call.
bool WriteChunks(grpc::ClientWriter<v1::ReconstructCaptureRequest>& writer, std::string_view bytes,
                 std::uint64_t& sent, std::uint64_t total, const UploadProgress& progress) {
  v1::ReconstructCaptureRequest chunk;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min(GraspdClient::kUploadChunkBytes, bytes.size() - at);
    chunk.set_chunk(std::string(bytes.substr(at, n)));
    if (!writer.Write(chunk)) return false;
    at += n;
    sent += n;
    if (progress) progress(sent, total);
  }
  return true;
}

}  // namespace

grpc::Status GraspdClient::ReconstructCapture(v1::ReconstructCaptureHeader header,
                                              const std::vector<CaptureUploadFrame>& frames,
                                              std::string_view cloud_ply,
                                              const UploadProgress& progress,
                                              v1::ReconstructCaptureResponse* response,
                                              const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_);
  std::unique_ptr<grpc::ClientWriter<v1::ReconstructCaptureRequest>> writer =
      capture_stub_->ReconstructCapture(&context, response);
  std::uint64_t total = frames.empty() ? cloud_ply.size() : 0;
  for (const CaptureUploadFrame& f : frames) total += f.image_bytes.size();
  header.set_frame_count(static_cast<std::uint32_t>(frames.size()));
  header.set_cloud_size_bytes(frames.empty() ? cloud_ply.size() : 0);
  v1::ReconstructCaptureRequest message;
  *message.mutable_header() = std::move(header);
  // A failed Write means the server ended the call; Finish() says why.
  bool open = writer->Write(message);
  std::uint64_t sent = 0;
  if (frames.empty()) {
    open = open && WriteChunks(*writer, cloud_ply, sent, total, progress);
  }
  for (std::size_t i = 0; open && i < frames.size(); ++i) {
    v1::CaptureFrameHeader& frame = *message.mutable_frame();
    frame = frames[i].header;
    frame.set_image_size_bytes(frames[i].image_bytes.size());
    open = writer->Write(message) &&
           WriteChunks(*writer, frames[i].image_bytes, sent, total, progress);
  }
  if (open) writer->WritesDone();
  return writer->Finish();
}

std::string FormatStatus(const grpc::Status& status) {
  return std::string(StatusCodeName(status.error_code())) + ": " + status.error_message();
}

}  // namespace graspd::client
