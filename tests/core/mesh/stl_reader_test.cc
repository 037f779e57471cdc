#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/core/mesh/mesh_test_util.h"

namespace graspd {
namespace {

void ExpectSameTriangles(const TriangleMesh& read, const TriangleMesh& expected) {
  ASSERT_EQ(read.triangles.size(), expected.triangles.size());
  ASSERT_EQ(read.vertices.size(), 3 * expected.triangles.size());  // not welded
  for (std::size_t t = 0; t < expected.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(read.triangles[t][k], 3 * t + k);
      EXPECT_TRUE(read.vertices[3 * t + k].isApprox(expected.vertices[expected.triangles[t][k]]));
    }
  }
}

TEST(StlReaderTest, BinaryUnitSquare) {
  const TriangleMesh square = testing::UnitSquare();
  Result<TriangleMesh> mesh = ReadMesh(testing::BinaryStl(square), MeshFormat::kStl, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  ExpectSameTriangles(*mesh, square);
  EXPECT_DOUBLE_EQ(SurfaceArea(*mesh), 1.0);
}

TEST(StlReaderTest, BinaryCubeWhoseHeaderStartsWithSolid) {
  const TriangleMesh cube = testing::UnitCube();
  std::string bytes = testing::BinaryStl(cube);
  bytes.replace(0, 5, "solid");  // as some CAD exporters write
  Result<TriangleMesh> mesh = ReadMesh(bytes, MeshFormat::kStl, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  ExpectSameTriangles(*mesh, cube);
  EXPECT_NEAR(SurfaceArea(*mesh), 6.0, 1e-9);
}

TEST(StlReaderTest, AsciiCube) {
  const TriangleMesh cube = testing::UnitCube();
  Result<TriangleMesh> mesh = ReadMesh(testing::AsciiStl(cube), MeshFormat::kStl, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  ExpectSameTriangles(*mesh, cube);
}

TEST(StlReaderTest, AsciiWithCrLfAndSolidName) {
  const std::string stl =
      "solid my part v2\r\nfacet normal 0 0 1\r\nouter loop\r\nvertex 0 0 0\r\n"
      "vertex 1 0 0\r\nvertex 0 1 0\r\nendloop\r\nendfacet\r\nendsolid my part v2\r\n";
  Result<TriangleMesh> mesh = ReadMesh(stl, MeshFormat::kStl, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->triangles.size(), 1u);
  EXPECT_DOUBLE_EQ(SurfaceArea(*mesh), 0.5);
}

}  // namespace
}  // namespace graspd
