#include "server/demonstration/analyze_demonstration_reactor.h"

#include <cstdint>
#include <utility>

namespace graspd::server {
namespace {

constexpr char kMethod[] = "/graspd.v1.DemonstrationService/AnalyzeDemonstration";

}  // namespace

AnalyzeDemonstrationReactor::AnalyzeDemonstrationReactor(ServiceContext& service,
                                                         const DemonstrationLimits& limits,
                                                         grpc::CallbackServerContext* context)
    : StrandStreamReactor(service, context, kMethod),
      stream_(limits, static_cast<std::uint64_t>(service.config.limits.max_decoded_pixels)) {}

MaybeError AnalyzeDemonstrationReactor::End() {
  std::int64_t frames = 0;
  MaybeError e = stream_.End([&](v1::AnalyzeDemonstrationResponse response) {
    if (response.has_result()) frames = response.result().frames_processed();
    Send(std::move(response));
  });
  if (!e) log().Add({"frames", frames});
  return e;
}

MaybeError AnalyzeDemonstrationReactor::Handle(v1::AnalyzeDemonstrationRequest& request) {
  const bool had_session = stream_.has_session();
  MaybeError e = stream_.Handle(
      request, [this](v1::AnalyzeDemonstrationResponse response) { Send(std::move(response)); });
  if (!had_session && stream_.has_session()) {
    log().Add({"parts", static_cast<std::int64_t>(stream_.part_count())});
  }
  return e;
}

}  // namespace graspd::server
