#pragma once
// The AnalyzeDemonstration stream's protocol, without gRPC: the set-up first
// (converted and sampled into a DemonstrationSession), then frames, glove
// samples and object poses in any interleaving, each answered with the
// progress of the frames it completed; End() processes what still waits and
// answers with the result. Errors name the field: FAILED_PRECONDITION "setup"
// for anything before the set-up, INVALID_ARGUMENT / RESOURCE_EXHAUSTED from
// the conversions and the session (a rejected message changes nothing). The
// reactor (analyze_demonstration_reactor.h) and the fuzz target drive it.
// Not thread-safe: one per stream.

#include <cstdint>
#include <functional>
#include <optional>

#include "core/common/result.h"
#include "core/io/decode_limits.h"
#include "core/pipelines/demonstration/demonstration_limits.h"
#include "core/pipelines/demonstration/demonstration_pipeline.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::server {

class DemonstrationStream {
 public:
  using Sink = std::function<void(v1::AnalyzeDemonstrationResponse)>;

  // `max_frame_pixels` (limits.max_decoded_pixels; 0 = none) bounds the size a
  // frame's PNG/JPEG header declares, checked before it is decoded.
  explicit DemonstrationStream(const DemonstrationLimits& limits,
                               std::uint64_t max_frame_pixels = 0)
      : limits_(limits) {
    frame_limits_.max_pixels = max_frame_pixels;
    frame_limits_.max_pixels_name = "limits.max_decoded_pixels";
  }

  // A `finish` message is accepted here and answered by End().
  MaybeError Handle(const v1::AnalyzeDemonstrationRequest& request, const Sink& send);
  MaybeError End(const Sink& send);

  bool has_session() const { return session_.has_value(); }
  std::size_t part_count() const { return session_ ? session_->setup().parts.size() : 0; }

 private:
  MaybeError Emit(Result<std::vector<ProcessedFrame>> frames, const Sink& send) const;

  const DemonstrationLimits limits_;
  DecodeLimits frame_limits_;
  std::optional<DemonstrationSession> session_;
};

}  // namespace graspd::server
