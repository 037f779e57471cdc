#pragma once
// One AnalyzeDemonstration stream on the shared strand machinery
// (server/strand_stream_reactor.h): the set-up first, then frames, glove
// samples and object poses, each answered with progress; `finish` (or a
// half-close) answers with the result and ends the stream OK.

#include <optional>

#include "graspd/v1/demonstration_service.pb.h"
#include "server/demonstration/demonstration_limits.h"
#include "server/demonstration/demonstration_session.h"
#include "server/strand_stream_reactor.h"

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
  MaybeError Emit(Result<std::vector<ProcessedFrame>> frames);

  const DemonstrationLimits limits_;
  std::optional<DemonstrationSession> session_;  // strand-only
};

}  // namespace graspd::server
