#pragma once
// One AnalyzeDemonstration stream on the shared strand machinery
// (server/calls/strand_stream_reactor.h) around a DemonstrationStream (the protocol:
// demonstration_stream.h): the set-up first, then frames, glove samples and
// object poses, each answered with progress; `finish` (or a half-close)
// answers with the result and ends the stream OK.

#include "core/pipelines/demonstration/demonstration_limits.h"
#include "graspd/v1/demonstration_service.pb.h"
#include "server/calls/strand_stream_reactor.h"
#include "server/demonstration/demonstration_stream.h"

namespace graspd::server {

class AnalyzeDemonstrationReactor final
    : public StrandStreamReactor<v1::AnalyzeDemonstrationRequest,
                                 v1::AnalyzeDemonstrationResponse> {
 public:
  AnalyzeDemonstrationReactor(ServiceContext& service, const DemonstrationLimits& limits,
                              grpc::CallbackServerContext* context);

 private:
  MaybeError Handle(v1::AnalyzeDemonstrationRequest& request) override;
  MaybeError End() override;
  bool IsFinal(const v1::AnalyzeDemonstrationRequest& request) const override {
    return request.has_finish();
  }
  DemonstrationStream stream_;  // strand-only
};

}  // namespace graspd::server
