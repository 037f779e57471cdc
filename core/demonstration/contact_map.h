#pragma once
// Per-model-point maps accumulated over a demonstration (docs/architecture.md, Pipeline E): a
// count v per point (incremented, or weighted, each frame the point is a grasp
// or contact point) and its histogram-equalized 0-255 form used for colouring
// (red channel = equalized v). Thread-safe (pure functions).

#include <cstdint>
#include <vector>

namespace graspd {

// Histogram equalization over the points with v > 0 only: each such point gets
// max(1, round(255 * F(v))) with F the empirical CDF of the positive values
// (fraction of positive points with value <= v), so the maximum maps to 255,
// equal counts map to equal values, the order of counts is kept, and any
// touched point stays visible (>= 1). Points with v <= 0 (or NaN) map to 0.
std::vector<std::uint8_t> EqualizeCounts(const std::vector<float>& counts);

}  // namespace graspd
