#pragma once
// Per-stage wall time of one pipeline call, reported to the caller, and the
// one clock every pipeline measures its stages with. Not thread-safe: one
// StageClock per call.

#include <chrono>
#include <string>
#include <vector>

namespace graspd {

struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

inline double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Appends {stage, ms since the previous Lap (or construction)} to `out`, which
// must outlive the clock.
class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& out)
      : out_(&out), start_(std::chrono::steady_clock::now()), lap_(start_) {}

  // Returns the stage's milliseconds.
  double Lap(std::string stage) {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - lap_).count();
    out_->push_back({std::move(stage), ms});
    lap_ = now;
    return ms;
  }
  // Restarts the current stage without recording (time spent elsewhere).
  void Restart() { lap_ = std::chrono::steady_clock::now(); }
  double TotalMs() const { return MillisecondsSince(start_); }

 private:
  std::vector<StageTiming>* out_;
  std::chrono::steady_clock::time_point start_, lap_;
};

}  // namespace graspd
