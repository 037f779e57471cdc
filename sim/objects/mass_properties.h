#pragma once
// Mass properties of a union of convex pieces at uniform density: centre of mass and the inertia
// tensor about it. Each piece is cut into tetrahedra from its vertex mean, which lies inside a
// convex piece, so the result does not depend on the triangles' winding (V-HACD output is not
// always consistently wound). Overlaps between pieces are counted twice, as V-HACD's pieces barely
// overlap. Precondition: pieces are convex and non-empty.

#include <vector>

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace graspd::sim {

struct MassProperties {
  double volume_m3 = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // in the pieces' frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();    // about the centre of mass
};

MassProperties ConvexPiecesMassProperties(const std::vector<TriangleMesh>& pieces, double mass_kg);

}  // namespace graspd::sim
