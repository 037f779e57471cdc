#include "core/demonstration/contact_map.h"

#include <algorithm>
#include <cmath>

namespace graspd {

std::vector<std::uint8_t> EqualizeCounts(const std::vector<float>& counts) {
  std::vector<float> positive;
  for (float v : counts) {
    if (v > 0.0f) positive.push_back(v);
  }
  std::sort(positive.begin(), positive.end());
  std::vector<std::uint8_t> out(counts.size(), 0);
  const double n = static_cast<double>(positive.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (!(counts[i] > 0.0f)) continue;
    const double at_or_below = static_cast<double>(
        std::upper_bound(positive.begin(), positive.end(), counts[i]) - positive.begin());
    out[i] = static_cast<std::uint8_t>(std::max(1.0, std::round(255.0 * at_or_below / n)));
  }
  return out;
}

}  // namespace graspd
