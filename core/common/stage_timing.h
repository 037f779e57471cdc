#pragma once
// Per-stage wall time of one pipeline call, reported to the caller.

#include <chrono>
#include <string>

namespace graspd {

struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

inline double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace graspd
