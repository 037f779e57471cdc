#pragma once
// The glove's fingertip samples p_GF over time, linearly interpolated to frame
// times. Samples must arrive in strictly increasing time. A frame at time t can
// be resolved once a sample at or after t has arrived (or the stream ended);
// outside [first sample, last sample] there is no glove data. Not thread-safe.

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"

namespace graspd {

class GloveTrack {
 public:
  explicit GloveTrack(std::size_t num_fingers) : num_fingers_(num_fingers) {}

  // INVALID_ARGUMENT "glove_sample.timestamp_s" (non-finite or not after the
  // previous sample), "glove_sample.fingertips_m" (count != fingers),
  // "glove_sample.fingertips_m[j]" (non-finite).
  MaybeError Add(double t_s, std::vector<Eigen::Vector3d> p_GF);

  // True when a sample at or after t_s is present.
  bool Covers(double t_s) const { return !samples_.empty() && samples_.back().t_s >= t_s; }

  // p_GF at t_s, interpolated between the samples around it; nullopt outside them.
  std::optional<std::vector<Eigen::Vector3d>> At(double t_s) const;

  // Forgets samples no longer needed for times >= t_s.
  void DropBefore(double t_s);

  std::size_t num_fingers() const { return num_fingers_; }
  // Samples held.
  std::size_t size() const { return samples_.size(); }

 private:
  struct Sample {
    double t_s = 0;
    std::vector<Eigen::Vector3d> p_GF;
  };
  std::size_t num_fingers_;
  std::deque<Sample> samples_;
  std::optional<double> last_t_s_;
};

}  // namespace graspd
