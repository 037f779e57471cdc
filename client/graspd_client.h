#pragma once
// C++ client for graspd (graspd.v1.GraspPlanningService, CaptureService.ReconstructCapture
// and grpc.health.v1.Health).
// Every call carries a deadline (CallOptions::deadline, else the client's
// default) and, when given, an `x-request-id` metadata entry the server logs and
// echoes. Calls return the gRPC status; on OK the out-parameter is filled.
// Thread-safe: one GraspdClient may be shared by many threads (gRPC stubs are).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <grpcpp/channel.h>
#include <grpcpp/support/status.h>

#include "graspd/v1/capture_service.grpc.pb.h"
#include "graspd/v1/grasp_planning_service.grpc.pb.h"
#include "proto/status_code_name.h"

namespace graspd::client {

// TLS towards graspd (client/channel_credentials.h). enabled = false: plaintext.
struct ClientTlsOptions {
  bool enabled = false;
  std::string ca_file;      // PEM roots that sign the server's certificate; "" = system roots
  std::string cert_file;    // PEM client certificate for mutual TLS; "" = none
  std::string key_file;     // PEM key of cert_file
  std::string server_name;  // overrides the name checked against the certificate ("" = host)
};

struct ClientOptions {
  // host:port, or any gRPC target: dns:///host:port resolves every address and
  // spreads calls over them round-robin (a headless Kubernetes Service).
  std::string address = "127.0.0.1:50051";
  ClientTlsOptions tls;
  // Sent as "authorization: Bearer <token>" on every call; "" = none. Without
  // TLS to an address that is not loopback or a unix socket the channel fails
  // every call instead (TokenTransportProblem, channel_credentials.h), and a
  // channel with a token never shares its connection (graspd binds a
  // connection to its first token).
  std::string token;
  int max_message_bytes = 64 << 20;  // send and receive limit (matches the server)
  std::chrono::milliseconds default_deadline{30'000};
  // A fresh channel per client instead of gRPC's shared subchannel pool (for
  // load generation: each client its own connection).
  bool exclusive_connection = false;
};

struct CallOptions {
  std::chrono::milliseconds deadline{0};  // <= 0: the client's default_deadline
  std::string request_id;                 // sent as x-request-id when non-empty
};

enum class ServingStatus { kUnknown, kServing, kNotServing, kServiceUnknown };
// "SERVING", "NOT_SERVING", "SERVICE_UNKNOWN", "UNKNOWN" (grpc.health.v1 names).
const char* ServingStatusName(ServingStatus status);

// Called after each chunk is written: bytes sent so far and the total.
using UploadProgress = std::function<void(std::uint64_t sent_bytes, std::uint64_t total_bytes)>;

// One frame of a capture upload: its header (image_size_bytes is set from
// image_bytes when sent) and the encoded JPEG/PNG image.
struct CaptureUploadFrame {
  graspd::v1::CaptureFrameHeader header;
  std::string image_bytes;
};

// A channel to options.address with its credentials (TLS or plaintext), the
// message-size limits and round-robin load balancing over resolved addresses.
std::shared_ptr<grpc::Channel> CreateClientChannel(const ClientOptions& options);

class GraspdClient {
 public:
  static constexpr std::size_t kUploadChunkBytes = 1 << 20;  // the API's per-chunk limit

  explicit GraspdClient(ClientOptions options);
  GraspdClient(std::shared_ptr<grpc::Channel> channel, ClientOptions options);

  // grpc.health.v1.Health/Check for `service` ("" = the whole server).
  grpc::Status Health(ServingStatus* status, const CallOptions& call = {},
                      const std::string& service = "");

  grpc::Status PlanGrasps(const graspd::v1::PlanGraspsRequest& request,
                          graspd::v1::PlanGraspsResponse* response, const CallOptions& call = {});

  // Removes a scene this client uploaded (NOT_FOUND for any other name).
  grpc::Status DeleteScene(const std::string& scene_name, graspd::v1::DeleteSceneResponse* response,
                           const CallOptions& call = {});

  // Streams the header (name, format, total size, frame) then `bytes` in chunks
  // of at most kUploadChunkBytes. An empty name lets the server pick one.
  grpc::Status UploadScene(const std::string& scene_name, std::string_view bytes,
                           graspd::v1::CloudFileFormat format, const UploadProgress& progress,
                           graspd::v1::UploadSceneResponse* response, const CallOptions& call = {},
                           const std::string& frame_id = "");

  // CaptureService.ReconstructCapture: the header (frame_count and
  // cloud_size_bytes are set here from what is sent), then each frame's header
  // and its image in chunks of at most kUploadChunkBytes — or, with no frames,
  // `cloud_ply` in chunks. `progress` counts image (or PLY) bytes.
  grpc::Status ReconstructCapture(graspd::v1::ReconstructCaptureHeader header,
                                  const std::vector<CaptureUploadFrame>& frames,
                                  std::string_view cloud_ply, const UploadProgress& progress,
                                  graspd::v1::ReconstructCaptureResponse* response,
                                  const CallOptions& call = {});

  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }

 private:
  ClientOptions options_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<graspd::v1::GraspPlanningService::Stub> stub_;
  std::unique_ptr<graspd::v1::CaptureService::Stub> capture_stub_;
};

using graspd::StatusCodeName;  // proto/status_code_name.h
// "<CODE_NAME>: <message>".
std::string FormatStatus(const grpc::Status& status);

}  // namespace graspd::client
