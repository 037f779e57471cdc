#pragma once
// Per-session limits of DemonstrationService.AnalyzeDemonstration. A value
// type; the defaults fit the server's 64 MiB message limit. Exceeding one is
// RESOURCE_EXHAUSTED naming the field.

#include <cstdint>
#include <string>
#include <utility>

#include "core/common/result.h"

namespace graspd {

struct DemonstrationLimits {
  std::int64_t max_mesh_bytes = 32LL << 20;   // one part's mesh file
  std::int64_t max_frame_bytes = 16LL << 20;  // one PNG/JPEG image
  std::uint64_t max_frames = 200'000;         // frames (or pose sets) per session
  std::uint32_t max_parts = 16;
  std::uint32_t max_fingers = 10;
  std::uint32_t max_points_per_part = 1'000'000;
  std::uint32_t default_points_per_part = 10'000;
  std::uint64_t max_pending_frames = 10'000;  // frames waiting for a later glove sample
  // Glove samples kept for frames still to come (a glove streaming without
  // frames would otherwise grow the session without end); ~100 s at 1 kHz.
  std::uint64_t max_pending_glove_samples = 100'000;
};

// INVALID_ARGUMENT naming "demonstration.<key>" for a limit < 1 or a
// default_points_per_part above max_points_per_part.
inline MaybeError ValidateDemonstrationLimits(const DemonstrationLimits& d) {
  const std::pair<const char*, bool> at_least_one[] = {
      {"max_mesh_bytes", d.max_mesh_bytes >= 1},
      {"max_frame_bytes", d.max_frame_bytes >= 1},
      {"max_frames", d.max_frames >= 1},
      {"max_parts", d.max_parts >= 1},
      {"max_fingers", d.max_fingers >= 1},
      {"max_points_per_part", d.max_points_per_part >= 1},
      {"default_points_per_part", d.default_points_per_part >= 1},
      {"max_pending_frames", d.max_pending_frames >= 1},
      {"max_pending_glove_samples", d.max_pending_glove_samples >= 1},
  };
  for (const auto& [key, ok] : at_least_one) {
    if (!ok)
      return InvalidArgument(std::string("demonstration.").append(key), "must be at least 1");
  }
  if (d.default_points_per_part > d.max_points_per_part) {
    return InvalidArgument("demonstration.default_points_per_part",
                           "must not exceed demonstration.max_points_per_part");
  }
  return std::nullopt;
}

}  // namespace graspd
