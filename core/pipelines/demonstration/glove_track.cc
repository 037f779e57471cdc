#include "core/pipelines/demonstration/glove_track.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace graspd {

MaybeError GloveTrack::Add(double t_s, std::vector<Eigen::Vector3d> p_GF) {
  if (!std::isfinite(t_s)) return InvalidArgument("glove_sample.timestamp_s", "must be finite");
  if (last_t_s_ && t_s <= *last_t_s_) {
    return InvalidArgument("glove_sample.timestamp_s",
                           "out of time order: " + std::to_string(t_s) +
                               " s is not after the previous sample's " +
                               std::to_string(*last_t_s_) + " s");
  }
  if (p_GF.size() != num_fingers_) {
    return InvalidArgument("glove_sample.fingertips_m",
                           std::to_string(p_GF.size()) + " fingertips, expected one per finger (" +
                               std::to_string(num_fingers_) + ")");
  }
  for (std::size_t j = 0; j < p_GF.size(); ++j) {
    if (!p_GF[j].allFinite()) {
      return InvalidArgument("glove_sample.fingertips_m[" + std::to_string(j) + "]",
                             "must be finite");
    }
  }
  last_t_s_ = t_s;
  samples_.push_back(Sample{t_s, std::move(p_GF)});
  return std::nullopt;
}

std::optional<std::vector<Eigen::Vector3d>> GloveTrack::At(double t_s) const {
  if (samples_.empty() || t_s < samples_.front().t_s || t_s > samples_.back().t_s) {
    return std::nullopt;
  }
  // First sample at or after t_s.
  auto after = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                [](const Sample& s, double t) { return s.t_s < t; });
  if (after->t_s == t_s || after == samples_.begin()) return after->p_GF;
  const Sample& b = *after;
  const Sample& a = *(after - 1);
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  std::vector<Eigen::Vector3d> p_GF(num_fingers_);
  for (std::size_t j = 0; j < num_fingers_; ++j) p_GF[j] = (1.0 - w) * a.p_GF[j] + w * b.p_GF[j];
  return p_GF;
}

void GloveTrack::DropBefore(double t_s) {
  // Keep the last sample before t_s: it brackets t_s from below.
  while (samples_.size() >= 2 && samples_[1].t_s <= t_s) samples_.pop_front();
}

}  // namespace graspd
