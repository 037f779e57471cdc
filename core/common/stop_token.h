#pragma once
// Cooperative cancellation for long-running core work. Pipelines poll
// ShouldStop() between stages (and inside long loops) and return
// kDeadlineExceeded / kCancelled when it fires. Thread-safe: the callback may
// be polled from the worker while the server cancels from another thread.

#include <functional>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace graspd {

class StopToken {
 public:
  // Never stops.
  StopToken() = default;
  // `poll` returns kDeadlineExceeded or kCancelled when the work must stop,
  // std::nullopt otherwise. It must be cheap and thread-safe.
  explicit StopToken(std::function<std::optional<ErrorCode>()> poll) : poll_(std::move(poll)) {}

  // An error naming `stage` when the work must stop; std::nullopt to go on.
  MaybeError Check(const std::string& stage) const {
    if (!poll_) return std::nullopt;
    std::optional<ErrorCode> code = poll_();
    if (!code) return std::nullopt;
    return Error{*code, "", "stopped before stage '" + stage + "'"};
  }

 private:
  std::function<std::optional<ErrorCode>()> poll_;
};

}  // namespace graspd
