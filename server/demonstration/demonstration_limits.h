#pragma once
// Per-session limits of DemonstrationService.AnalyzeDemonstration. A value
// type; the defaults fit the server's 64 MiB message limit. Exceeding one is
// RESOURCE_EXHAUSTED naming the field.

#include <cstdint>

namespace graspd::server {

struct DemonstrationLimits {
  std::int64_t max_mesh_bytes = 32LL << 20;   // one part's mesh file
  std::int64_t max_frame_bytes = 16LL << 20;  // one PNG/JPEG image
  std::uint64_t max_frames = 200'000;         // frames (or pose sets) per session
  std::uint32_t max_parts = 16;
  std::uint32_t max_fingers = 10;
  std::uint32_t max_points_per_part = 1'000'000;
  std::uint32_t default_points_per_part = 10'000;
  std::uint64_t max_pending_frames = 10'000;  // frames waiting for a later glove sample
};

}  // namespace graspd::server
