#pragma once
// graspd.v1.CaptureService on gRPC's callback API: each ReconstructCapture
// stream gets its own reactor (reconstruct_capture_reactor.h) sharing the
// ServiceContext's planning pool, limits (config.capture) and loaded depth
// planner. Thread-safe.

#include <grpcpp/grpcpp.h>

#include "graspd/v1/capture_service.grpc.pb.h"
#include "server/calls/service_context.h"

namespace graspd::server {

inline constexpr char kCaptureServiceName[] = "graspd.v1.CaptureService";

class CaptureServiceImpl final : public v1::CaptureService::CallbackService {
 public:
  explicit CaptureServiceImpl(ServiceContext& context) : context_(context) {}

  grpc::ServerReadReactor<v1::ReconstructCaptureRequest>* ReconstructCapture(
      grpc::CallbackServerContext* context, v1::ReconstructCaptureResponse* response) override;

 private:
  ServiceContext& context_;
};

}  // namespace graspd::server
