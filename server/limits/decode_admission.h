#pragma once
// The DecodeLimits (core/io/decode_limits.h) one call decodes under: the
// per-request limits.max_decoded_points / limits.max_decoded_pixels, named by
// their keys, and an admit hook that reserves the decoded size from the
// server-wide limits.max_decoded_bytes_in_flight budget into `held`. The call
// keeps `held` while the decoded data lives (to its reply) and the bytes come
// back when it is destroyed; a decode that does not fit is refused at once
// (RESOURCE_EXHAUSTED naming the key; the client retries), never queued, so
// no worker blocks on memory. Thread-safe as ByteBudget; `held` is the call's.

#include "core/io/decode_limits.h"
#include "server/config/server_config.h"
#include "server/limits/byte_budget.h"

namespace graspd::server {

// `budget` null: no in-flight budget (tests that build a context by hand).
DecodeLimits ServiceDecodeLimits(const ServiceLimits& limits, ByteBudget* budget,
                                 ByteReservation& held);

}  // namespace graspd::server
