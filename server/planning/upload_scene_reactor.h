#pragma once
// One UploadScene stream: a header first (scene name, format, declared size),
// then chunks of at most `upload_chunk_max_bytes` adding up exactly to the
// declared size. At the end the bytes are parsed on the planning pool and the
// cloud is committed to the scene store; any earlier end (truncation, error,
// cancellation, limits.session_idle_timeout_ms of client silence) drops the
// reservation, so nothing of the scene remains. A session for admission
// (server/limits). Deletes itself when gRPC is done with it.

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/call_log.h"
#include "server/calls/service_context.h"
#include "server/scenes/scene_store.h"

namespace graspd::server {

// INVALID_ARGUMENT ("header.scene_name") unless 1–128 of [A-Za-z0-9_.-].
MaybeError ValidateSceneName(const std::string& name);

class UploadSceneReactor final : public grpc::ServerReadReactor<v1::UploadSceneRequest> {
 public:
  UploadSceneReactor(ServiceContext& service, grpc::CallbackServerContext* context,
                     v1::UploadSceneResponse* response);

  void OnReadDone(bool ok) override;
  void OnDone() override {
    ticket_.StopIdleWatch();
    delete this;
  }

 private:
  MaybeError Consume(v1::UploadSceneRequest& message);
  MaybeError BeginUpload(const v1::UploadSceneHeader& header);
  void EndOfStream();
  void ParseAndCommit();
  void Reply(const grpc::Status& status);
  // The admission watchdog's idle callback.
  bool EndIdle(const Error& idle);

  ServiceContext& service_;
  grpc::CallbackServerContext* context_;
  v1::UploadSceneResponse* response_;
  CallLog log_;
  v1::UploadSceneRequest message_;
  std::optional<v1::UploadSceneHeader> header_;
  std::optional<SceneStore::Reservation> reservation_;
  std::string bytes_;
  // Reads and the idle callback (another thread) take turns while the upload streams.
  std::mutex mu_;
  bool input_ended_ = false;  // under mu_
  bool replied_ = false;      // under mu_ until input_ended_
  AdmissionTicket ticket_;
};

}  // namespace graspd::server
