#pragma once
// A read-only view of a row-major float image (a per-pixel grasp map) owned
// elsewhere. Pixel (u, v) = column u, row v.

#include <cstddef>

namespace graspd {

struct MapView {
  const float* data = nullptr;
  int width = 0, height = 0;
  std::size_t row_stride = 0;  // in floats, >= width
  float at(int u, int v) const { return data[static_cast<std::size_t>(v) * row_stride + u]; }
};

}  // namespace graspd
