#include "server/limits/byte_budget.h"

#include <utility>

namespace graspd::server {

ByteReservation::ByteReservation(ByteReservation&& other) noexcept
    : budget_(std::exchange(other.budget_, nullptr)), bytes_(std::exchange(other.bytes_, 0)) {}

ByteReservation& ByteReservation::operator=(ByteReservation&& other) noexcept {
  if (this != &other) {
    reset();
    budget_ = std::exchange(other.budget_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

MaybeError ByteReservation::Grow(std::int64_t more) {
  if (budget_ == nullptr) return Error{ErrorCode::kInternal, "", "growing an empty reservation"};
  if (MaybeError e = budget_->Take(more)) return e;
  bytes_ += more;
  return std::nullopt;
}

void ByteReservation::reset() {
  if (budget_ != nullptr) std::exchange(budget_, nullptr)->Give(bytes_);
  bytes_ = 0;
}

ByteBudget::ByteBudget(std::int64_t limit_bytes, std::string key)
    : limit_bytes_(limit_bytes), key_(std::move(key)) {}

Result<ByteReservation> ByteBudget::Reserve(std::int64_t bytes) {
  if (MaybeError e = Take(bytes)) return *e;
  return ByteReservation(this, bytes);
}

std::int64_t ByteBudget::used_bytes() const {
  std::lock_guard lock(mu_);
  return used_bytes_;
}

MaybeError ByteBudget::Take(std::int64_t bytes) {
  std::lock_guard lock(mu_);
  if (bytes < 0 || bytes > limit_bytes_) {
    return Error{ErrorCode::kResourceExhausted, key_,
                 std::to_string(bytes) + " bytes exceed the whole budget of " +
                     std::to_string(limit_bytes_) + " bytes; send less"};
  }
  if (bytes > limit_bytes_ - used_bytes_) {
    return Error{ErrorCode::kResourceExhausted, key_,
                 std::to_string(bytes) + " bytes do not fit: " + std::to_string(used_bytes_) +
                     " of " + std::to_string(limit_bytes_) +
                     " are held by other calls; retry later"};
  }
  used_bytes_ += bytes;
  return std::nullopt;
}

void ByteBudget::Give(std::int64_t bytes) {
  std::lock_guard lock(mu_);
  used_bytes_ -= bytes;
}

}  // namespace graspd::server
