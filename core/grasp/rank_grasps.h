#pragma once
// The one ranking every planner applies to its grasps before answering: best
// score first, ties in their incoming order (stable, so answers are
// reproducible), at most `max_grasps` kept. Pure function; thread-safe.

#include <cstddef>
#include <limits>
#include <vector>

#include "core/grasp/grasp.h"

namespace graspd {

void RankGrasps(std::vector<Grasp>& grasps,
                std::size_t max_grasps = std::numeric_limits<std::size_t>::max());

}  // namespace graspd
