#pragma once
// Polling for a condition that another thread (a server's, a bridge's) makes true: tests wait on it
// instead of sleeping a fixed time.

#include <chrono>
#include <functional>
#include <thread>

namespace graspd::testing {

// Calls `done` every 2 ms until it returns true (→ true) or `timeout` has passed (→ false, after
// one last call). Thread-safe as `done` is.
inline bool WaitFor(const std::function<bool()>& done,
                    std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > give_up) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace graspd::testing
