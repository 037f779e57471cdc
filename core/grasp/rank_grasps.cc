#include "core/grasp/rank_grasps.h"

#include <algorithm>

namespace graspd {

void RankGrasps(std::vector<Grasp>& grasps, std::size_t max_grasps) {
  std::stable_sort(grasps.begin(), grasps.end(),
                   [](const Grasp& a, const Grasp& b) { return a.score > b.score; });
  if (grasps.size() > max_grasps) grasps.resize(max_grasps);
}

}  // namespace graspd
