#include "core/antipodal/grasp_ranking.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace graspd {

std::vector<std::size_t> RankAndDeduplicate(const std::vector<HandCandidate>& candidates,
                                            float distance_m, float angle_deg,
                                            std::size_t max_count) {
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].score > candidates[b].score;
  });
  const float distance2 = distance_m * distance_m;
  const float cos_angle = std::cos(angle_deg * std::numbers::pi_v<float> / 180.0f);
  std::vector<std::size_t> kept;
  for (std::size_t i : order) {
    if (kept.size() >= max_count) break;
    const HandCandidate& c = candidates[i];
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](std::size_t k) {
      const HandCandidate& o = candidates[k];
      return (c.p_FG - o.p_FG).squaredNorm() < distance2 &&
             c.R_FG.col(2).dot(o.R_FG.col(2)) >= cos_angle &&
             std::abs(c.R_FG.col(0).dot(o.R_FG.col(0))) >= cos_angle;
    });
    if (!duplicate) kept.push_back(i);
  }
  return kept;
}

}  // namespace graspd
