#pragma once
// Which frames of a capture to match (pipeline D's sparse reconstruction):
// each frame with its nearest frames by camera pose. The pose distance is
// |c_i - c_j| / D + (1 - cos θ_ij), with c the camera centres, θ the angle
// between the viewing directions and D the cameras' median distance to the
// point their optical axes converge on (1 m when they do not converge, e.g. a
// camera sliding sideways), so that position and direction weigh alike.
// Frames whose viewing directions differ by more than max_view_angle_deg are
// never paired (they cannot see the same side of the scene). Thread-safe.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"

namespace graspd {

struct FramePairOptions {
  int neighbours = 4;
  double max_view_angle_deg = 75.0;
};

// Pairs (i < j), sorted, without repeats. Poses must be finite (callers validate).
std::vector<std::pair<std::uint32_t, std::uint32_t>> SelectFramePairs(
    const std::vector<Pose>& X_WC, const FramePairOptions& options);

// The least-squares point closest to all optical axes (z of each camera),
// when it is well defined and in front of most cameras.
std::optional<Eigen::Vector3d> ConvergencePoint(const std::vector<Pose>& X_WC);

}  // namespace graspd
