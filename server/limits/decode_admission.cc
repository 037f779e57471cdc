#include "server/limits/decode_admission.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace graspd::server {

DecodeLimits ServiceDecodeLimits(const ServiceLimits& limits, ByteBudget* budget,
                                 ByteReservation& held) {
  DecodeLimits out;
  out.max_points = static_cast<std::uint64_t>(limits.max_decoded_points);
  out.max_pixels = static_cast<std::uint64_t>(limits.max_decoded_pixels);
  out.max_points_name = "limits.max_decoded_points";
  out.max_pixels_name = "limits.max_decoded_pixels";
  if (budget != nullptr) {
    out.admit = [budget, &held](std::uint64_t bytes) -> MaybeError {
      constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      Result<ByteReservation> r = budget->Reserve(static_cast<std::int64_t>(std::min(bytes, kMax)));
      if (!r.ok()) return r.error();
      if (held.bytes() == 0) {
        held = std::move(r).value();
        return std::nullopt;
      }
      // A second decode of the same call (depth then colour, several views): hold both.
      r->reset();
      return held.Grow(static_cast<std::int64_t>(std::min(bytes, kMax)));
    };
  }
  return out;
}

}  // namespace graspd::server
