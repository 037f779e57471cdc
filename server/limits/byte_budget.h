#pragma once
// A server-wide byte budget shared by many calls (limits.max_decoded_bytes_in_flight,
// capture.max_total_bytes_all_captures): a call reserves the bytes it is about
// to hold and the reservation gives them back when reset or destroyed. A
// reservation that does not fit is refused at once with RESOURCE_EXHAUSTED
// whose field is the budget's config key; nothing waits, so a refused client
// retries with backoff and no worker thread blocks on memory. Thread-safe.

#include <cstdint>
#include <mutex>
#include <string>

#include "core/common/result.h"

namespace graspd::server {

class ByteBudget;

// Bytes held against one ByteBudget. Movable; a default one holds nothing.
class ByteReservation {
 public:
  ByteReservation() = default;
  ByteReservation(ByteReservation&& other) noexcept;
  ByteReservation& operator=(ByteReservation&& other) noexcept;
  ByteReservation(const ByteReservation&) = delete;
  ByteReservation& operator=(const ByteReservation&) = delete;
  ~ByteReservation() { reset(); }

  // Holds `more` bytes in addition; RESOURCE_EXHAUSTED (unchanged) when they do not fit.
  MaybeError Grow(std::int64_t more);
  std::int64_t bytes() const { return bytes_; }
  // Gives the bytes back. Idempotent.
  void reset();

 private:
  friend class ByteBudget;
  ByteReservation(ByteBudget* budget, std::int64_t bytes) : budget_(budget), bytes_(bytes) {}
  ByteBudget* budget_ = nullptr;
  std::int64_t bytes_ = 0;
};

class ByteBudget {
 public:
  // `limit_bytes` >= 0; `key` names the limit in refusals.
  ByteBudget(std::int64_t limit_bytes, std::string key);
  ByteBudget(const ByteBudget&) = delete;
  ByteBudget& operator=(const ByteBudget&) = delete;

  // RESOURCE_EXHAUSTED (field key()) when used_bytes() + bytes > the limit.
  Result<ByteReservation> Reserve(std::int64_t bytes);

  std::int64_t used_bytes() const;
  std::int64_t limit_bytes() const { return limit_bytes_; }
  const std::string& key() const { return key_; }

 private:
  friend class ByteReservation;
  MaybeError Take(std::int64_t bytes);
  void Give(std::int64_t bytes);

  const std::int64_t limit_bytes_;
  const std::string key_;
  mutable std::mutex mu_;
  std::int64_t used_bytes_ = 0;
};

}  // namespace graspd::server
