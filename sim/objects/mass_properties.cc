#include "sim/objects/mass_properties.h"

#include <cmath>

#include "core/common/check.h"

namespace graspd::sim {

MassProperties ConvexPiecesMassProperties(const std::vector<TriangleMesh>& pieces, double mass_kg) {
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();  // integral of p p^T dV about the origin
  for (const TriangleMesh& piece : pieces) {
    GRASPD_CHECK(!piece.vertices.empty());
    Eigen::Vector3d apex = Eigen::Vector3d::Zero();
    for (const auto& v : piece.vertices) apex += v.cast<double>();
    apex /= static_cast<double>(piece.vertices.size());
    for (const auto& t : piece.triangles) {
      const Eigen::Vector3d a = piece.vertices[t[0]].cast<double>();
      const Eigen::Vector3d b = piece.vertices[t[1]].cast<double>();
      const Eigen::Vector3d c = piece.vertices[t[2]].cast<double>();
      const double v = std::abs((a - apex).dot((b - apex).cross(c - apex))) / 6.0;
      const Eigen::Vector3d sum = apex + a + b + c;
      volume += v;
      first_moment += v * sum / 4.0;
      // For a tetrahedron: integral of p p^T = V/20 (sum_i p_i p_i^T + s s^T), s = sum_i p_i.
      second_moment += v / 20.0 *
                       (apex * apex.transpose() + a * a.transpose() + b * b.transpose() +
                        c * c.transpose() + sum * sum.transpose());
    }
  }
  GRASPD_CHECK_MSG(volume > 0, "convex pieces with no volume");
  MassProperties out;
  out.volume_m3 = volume;
  out.center_of_mass = first_moment / volume;
  const double density = mass_kg / volume;
  const Eigen::Matrix3d covariance =
      density * (second_moment - volume * out.center_of_mass * out.center_of_mass.transpose());
  out.inertia_kgm2 = covariance.trace() * Eigen::Matrix3d::Identity() - covariance;
  return out;
}

}  // namespace graspd::sim
