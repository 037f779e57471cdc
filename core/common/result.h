#pragma once
// Typed errors for bad input and a small Result<T> carrying either a value or
// an Error. Core code never throws for bad input; the server maps ErrorCode to
// a gRPC status one to one (server/conversion/status_mapping.h).

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "core/common/check.h"

namespace graspd {

enum class ErrorCode {
  kInvalidArgument,     // malformed input; `field` names what is wrong
  kNotFound,            // an unknown name (scene, robot, class)
  kFailedPrecondition,  // a model, detector or robot is not ready
  kResourceExhausted,   // a limit was hit
  kDeadlineExceeded,    // the caller's deadline passed between stages
  kCancelled,           // the caller cancelled
  kUnimplemented,       // a valid request this build cannot serve
  kInternal,            // an unexpected failure that is not the caller's fault
};

const char* ErrorCodeName(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string field;    // dotted path of the offending field, e.g. "cloud.point_step"
  std::string message;  // why; never contains raw payload bytes

  // "field: message", or just the message when no field applies.
  std::string ToString() const { return field.empty() ? message : field + ": " + message; }
};

inline Error InvalidArgument(std::string field, std::string message) {
  return Error{ErrorCode::kInvalidArgument, std::move(field), std::move(message)};
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    GRASPD_CHECK_MSG(ok(), "value() on an error Result");
    return std::get<T>(v_);
  }
  T& value() & {
    GRASPD_CHECK_MSG(ok(), "value() on an error Result");
    return std::get<T>(v_);
  }
  T&& value() && {
    GRASPD_CHECK_MSG(ok(), "value() on an error Result");
    return std::get<T>(std::move(v_));
  }
  const Error& error() const {
    GRASPD_CHECK_MSG(!ok(), "error() on an ok Result");
    return std::get<Error>(v_);
  }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }

 private:
  std::variant<T, Error> v_;
};

// Result<void> equivalent: std::nullopt on success.
using MaybeError = std::optional<Error>;

}  // namespace graspd
