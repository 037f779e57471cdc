#pragma once
// Small hand-made meshes and writers for the mesh reader tests.

#include <cstdint>
#include <cstring>
#include <string>

#include <Eigen/Geometry>

#include "core/mesh/triangle_mesh.h"

namespace graspd::testing {

// The unit square [0,1]^2 at z = 0 as two triangles (counter-clockwise, +z).
inline TriangleMesh UnitSquare() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Unit cube [0,1]^3 as 12 outward-facing triangles.
inline TriangleMesh UnitCube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

inline void AppendFloat(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);  // the test machines are little-endian, as binary STL is
  out.append(b, 4);
}

inline std::string BinaryStl(const TriangleMesh& m) {
  std::string out(80, ' ');
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  char count[4];
  std::memcpy(count, &n, 4);
  out.append(count, 4);
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) AppendFloat(out, 0.0f);
    for (std::uint32_t i : t) {
      for (int k = 0; k < 3; ++k) AppendFloat(out, m.vertices[i][k]);
    }
    out.append(2, '\0');
  }
  return out;
}

inline std::string AsciiStl(const TriangleMesh& m) {
  std::string out = "solid test\n";
  for (const auto& t : m.triangles) {
    out += "  facet normal 0 0 1\n    outer loop\n";
    for (std::uint32_t i : t) {
      out += "      vertex " + std::to_string(m.vertices[i].x()) + " " +
             std::to_string(m.vertices[i].y()) + " " + std::to_string(m.vertices[i].z()) + "\n";
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid test\n";
}

inline double TriangleArea(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  const Eigen::Vector3d a = m.vertices[tri[0]].cast<double>();
  return 0.5 * (m.vertices[tri[1]].cast<double>() - a)
                   .cross(m.vertices[tri[2]].cast<double>() - a)
                   .norm();
}

}  // namespace graspd::testing
