#pragma once
// Uniform random points on a mesh surface: a triangle is chosen with
// probability proportional to its area, then a point uniformly inside it
// (square-root barycentric sampling). Deterministic: the same mesh, options and
// seed give bit-identical samples on every platform (own PRNG and own
// uniform-to-float mapping, no std::*_distribution).
// Thread-safe (no shared state).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"
#include "core/mesh/triangle_mesh.h"

namespace graspd {

struct SurfaceSamplingOptions {
  // Number of samples; 0 = derive from points_per_m2 * surface area (rounded,
  // at least 1).
  std::uint32_t num_points = 0;
  double points_per_m2 = 1e6;  // used only when num_points == 0; must be > 0 then
  std::uint64_t seed = 0;
};

struct SurfaceSamples {
  std::vector<Eigen::Vector3f> points;   // p_PS, in the mesh frame, mesh units (m)
  std::vector<Eigen::Vector3f> normals;  // unit face normals (right-hand winding)
  std::vector<std::uint32_t> triangle;   // index of the triangle each sample lies on
  double surface_area_m2 = 0.0;          // total area of the mesh
};

// INVALID_ARGUMENT ("sampling.mesh") for a mesh without triangles, with an
// out-of-range index or non-finite vertex, or whose total area is zero;
// ("sampling.points_per_m2") for a non-positive / non-finite density when it
// is used; ("sampling.num_points") when the derived count exceeds 10^8.
Result<SurfaceSamples> SampleSurface(const TriangleMesh& mesh,
                                     const SurfaceSamplingOptions& options);

}  // namespace graspd
