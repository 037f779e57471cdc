#include "client/graspd_client.h"

#include <algorithm>
#include <utility>

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/support/channel_arguments.h>

#include "client/call_context.h"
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
  if (options.exclusive_connection) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return grpc::CreateCustomChannel(options.address, grpc::InsecureChannelCredentials(), args);
}

GraspdClient::GraspdClient(ClientOptions options)
    : GraspdClient(CreateClientChannel(options), options) {}

GraspdClient::GraspdClient(std::shared_ptr<grpc::Channel> channel, ClientOptions options)
    : options_(std::move(options)),
      channel_(std::move(channel)),
      stub_(v1::GraspPlanningService::NewStub(channel_)) {}

grpc::Status GraspdClient::Health(ServingStatus* status, const CallOptions& call,
                                  const std::string& service) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_.default_deadline);
  return CheckHealth(channel_, context, service, status);
}

grpc::Status GraspdClient::PlanGrasps(const v1::PlanGraspsRequest& request,
                                      v1::PlanGraspsResponse* response, const CallOptions& call) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_.default_deadline);
  return stub_->PlanGrasps(&context, request, response);
}

grpc::Status GraspdClient::UploadScene(const std::string& scene_name, std::string_view bytes,
                                       v1::CloudFileFormat format, const UploadProgress& progress,
                                       v1::UploadSceneResponse* response, const CallOptions& call,
                                       const std::string& frame_id) {
  grpc::ClientContext context;
  PrepareContext(context, call, options_.default_deadline);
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

std::string FormatStatus(const grpc::Status& status) {
  return std::string(StatusCodeName(status.error_code())) + ": " + status.error_message();
}

}  // namespace graspd::client
