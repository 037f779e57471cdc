#include <cstring>

#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/core/mesh/mesh_test_util.h"

namespace graspd {
namespace {

template <typename T>
void Append(std::string& out, T v, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

// The unit cube as 6 quads, with an extra vertex property and an extra element.
std::string BinaryCubePly(bool big_endian) {
  const TriangleMesh cube = testing::UnitCube();
  std::string out = std::string("ply\nformat ") +
                    (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
                    "property uchar alpha\nproperty double z\nelement edge 1\n"
                    "property list uchar int pair\nelement face 6\nproperty uchar flags\n"
                    "property list uchar uint vertex_indices\nend_header\n";
  for (const auto& v : cube.vertices) {
    Append<double>(out, v.x(), big_endian);
    Append<double>(out, v.y(), big_endian);
    Append<std::uint8_t>(out, 7, big_endian);
    Append<double>(out, v.z(), big_endian);
  }
  Append<std::uint8_t>(out, 2, big_endian);
  Append<std::int32_t>(out, 0, big_endian);
  Append<std::int32_t>(out, 1, big_endian);
  for (std::size_t q = 0; q < 6; ++q) {
    Append<std::uint8_t>(out, 0, big_endian);
    Append<std::uint8_t>(out, 4, big_endian);
    const auto& t0 = cube.triangles[2 * q];
    const auto& t1 = cube.triangles[2 * q + 1];
    for (std::uint32_t i : {t0[0], t0[1], t0[2], t1[2]}) Append<std::uint32_t>(out, i, big_endian);
  }
  return out;
}

TEST(PlyMeshReaderTest, AsciiUnitSquare) {
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment square\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nproperty float confidence\nelement face 2\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n3 0 1 2\n3 0 2 3\n";
  Result<TriangleMesh> mesh = ReadMesh(ply, MeshFormat::kPly, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->vertices.size(), 4u);
  ASSERT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_DOUBLE_EQ(SurfaceArea(*mesh), 1.0);
}

TEST(PlyMeshReaderTest, AsciiQuadIsFanTriangulated) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_index\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  Result<TriangleMesh> mesh = ReadMesh(ply, MeshFormat::kPly, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->triangles.size(), 2u);
}

TEST(PlyMeshReaderTest, BinaryLittleAndBigEndianCube) {
  for (bool big_endian : {false, true}) {
    Result<TriangleMesh> mesh = ReadMesh(BinaryCubePly(big_endian), MeshFormat::kPly, "mesh");
    ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
    EXPECT_EQ(mesh->vertices.size(), 8u);
    EXPECT_EQ(mesh->triangles.size(), 12u);
    EXPECT_NEAR(SurfaceArea(*mesh), 6.0, 1e-12);
    EXPECT_EQ(mesh->triangles, testing::UnitCube().triangles);
  }
}

}  // namespace
}  // namespace graspd
