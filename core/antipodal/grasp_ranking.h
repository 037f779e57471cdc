#pragma once
// Ranking of the antipodal sampler's passing hands: best score first, near
// duplicates dropped, capped. Deterministic: ties keep generation order.
// Thread-safe (pure).

#include <cstddef>
#include <vector>

#include "core/antipodal/hand_evaluator.h"

namespace graspd {

// Indices into `candidates`, best first. A candidate is a duplicate of a kept
// one when their origins are closer than `distance_m` and both their
// approach axes and their closing axes (either sign: swapping the fingers is
// the same grasp) are within `angle_deg`. At most `max_count`.
std::vector<std::size_t> RankAndDeduplicate(const std::vector<HandCandidate>& candidates,
                                            float distance_m, float angle_deg,
                                            std::size_t max_count);

}  // namespace graspd
