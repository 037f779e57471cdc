// Area-weighted triangle choice by binary search in the cumulative areas, then
// p = (1 - sqrt(u)) a + sqrt(u) (1 - w) b + sqrt(u) w c, which is uniform over
// the triangle. SplitMix64 and a 53-bit mantissa mapping keep the samples
// identical across standard libraries.
#include "core/mesh/surface_sampler.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace graspd {
namespace {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  // Uniform in [0, 1).
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

constexpr double kMaxSamples = 1e8;

}  // namespace

Result<SurfaceSamples> SampleSurface(const TriangleMesh& mesh,
                                     const SurfaceSamplingOptions& options) {
  const std::string field = "sampling.mesh";
  if (mesh.triangles.empty()) return InvalidArgument(field, "mesh has no triangles");
  for (const Eigen::Vector3f& v : mesh.vertices) {
    if (!v.allFinite()) return InvalidArgument(field, "mesh has a non-finite vertex");
  }
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::uint32_t i : tri) {
      if (i >= mesh.vertices.size()) {
        return InvalidArgument(field, "triangle " + std::to_string(t) + " has vertex index " +
                                          std::to_string(i) + " out of range");
      }
    }
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    total += 0.5 * (mesh.vertices[tri[1]].cast<double>() - a)
                       .cross(mesh.vertices[tri[2]].cast<double>() - a)
                       .norm();
    cumulative[t] = total;
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    return InvalidArgument(field, "mesh has zero surface area");
  }
  double wanted = options.num_points;
  if (options.num_points == 0) {
    if (!(options.points_per_m2 > 0.0) || !std::isfinite(options.points_per_m2)) {
      return InvalidArgument("sampling.points_per_m2", "must be positive and finite");
    }
    wanted = std::max(1.0, std::round(options.points_per_m2 * total));
  }
  if (wanted > kMaxSamples) {
    return InvalidArgument("sampling.num_points",
                           std::to_string(wanted) + " samples exceed the limit of 1e8");
  }
  const auto n = static_cast<std::size_t>(wanted);
  SurfaceSamples out;
  out.surface_area_m2 = total;
  out.points.reserve(n);
  out.normals.reserve(n);
  out.triangle.reserve(n);
  SplitMix64 rng(options.seed);
  for (std::size_t s = 0; s < n; ++s) {
    const double pick = rng.Uniform() * total;
    // upper_bound skips zero-area triangles: their cumulative equals the previous one.
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        cumulative.size() - 1);
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[tri[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[tri[2]].cast<double>();
    const double r = std::sqrt(rng.Uniform());
    const double w = rng.Uniform();
    const Eigen::Vector3d p = (1.0 - r) * a + r * (1.0 - w) * b + r * w * c;
    out.points.push_back(p.cast<float>());
    out.normals.push_back((b - a).cross(c - a).normalized().cast<float>());
    out.triangle.push_back(static_cast<std::uint32_t>(t));
  }
  return out;
}

}  // namespace graspd
