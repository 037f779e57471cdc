#pragma once
// graspd.v1.DemonstrationService on gRPC's callback API: each
// AnalyzeDemonstration stream gets its own reactor
// (analyze_demonstration_reactor.h) sharing the ServiceContext's planning pool.
// Thread-safe.

#include <grpcpp/grpcpp.h>

#include "core/pipelines/demonstration/demonstration_limits.h"
#include "graspd/v1/demonstration_service.grpc.pb.h"
#include "server/calls/service_context.h"

namespace graspd::server {

inline constexpr char kDemonstrationServiceName[] = "graspd.v1.DemonstrationService";

class DemonstrationServiceImpl final : public v1::DemonstrationService::CallbackService {
 public:
  explicit DemonstrationServiceImpl(ServiceContext& context, DemonstrationLimits limits = {})
      : context_(context), limits_(limits) {}

  grpc::ServerBidiReactor<v1::AnalyzeDemonstrationRequest, v1::AnalyzeDemonstrationResponse>*
  AnalyzeDemonstration(grpc::CallbackServerContext* context) override;

 private:
  ServiceContext& context_;
  const DemonstrationLimits limits_;
};

}  // namespace graspd::server
