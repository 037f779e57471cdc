#pragma once
// Tiny hand-built object for the simulator's tests: an axis-aligned box, base on z = 0.

#include <string>

#include "sim/objects/object_set.h"

namespace graspd::sim::testing {

inline TriangleMesh BoxMesh(double sx, double sy, double sz, double z0 = 0.0) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(static_cast<float>((i & 1 ? 0.5 : -0.5) * sx),
                            static_cast<float>((i & 2 ? 0.5 : -0.5) * sy),
                            static_cast<float>(z0 + (i & 4 ? sz : 0.0)));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

inline ObjectModel BoxObject(double sx, double sy, double sz, double mass_kg,
                             const std::string& name = "box") {
  auto model = ObjectModelFromParts(name, mass_kg, {BoxMesh(sx, sy, sz)});
  GRASPD_CHECK(model.ok());
  return std::move(model).value();
}

}  // namespace graspd::sim::testing
