#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/core/mesh/mesh_test_util.h"

namespace graspd {
namespace {

TEST(ObjReaderTest, ReadsUnitSquareOfTwoTriangles) {
  const std::string obj = "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  Result<TriangleMesh> mesh = ReadMesh(obj, MeshFormat::kObj, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->vertices.size(), 4u);
  ASSERT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(mesh->triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_DOUBLE_EQ(SurfaceArea(*mesh), 1.0);
}

TEST(ObjReaderTest, FanTriangulatesQuadsWithTextureAndNormalIndices) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\n";
  Result<TriangleMesh> mesh = ReadMesh(obj, MeshFormat::kObj, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  ASSERT_EQ(mesh->triangles.size(), 2u);
  EXPECT_EQ(mesh->triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
}

TEST(ObjReaderTest, ReadsSlashForms) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1//1 2//1 3//1\nf 1/2 2/2 4/2\n";
  Result<TriangleMesh> mesh = ReadMesh(obj, MeshFormat::kObj, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->triangles.size(), 2u);
}

TEST(ObjReaderTest, NegativeIndicesAreRelativeToVerticesSoFar) {
  // A cube written face by face with relative indices, as some exporters do.
  std::string obj;
  const TriangleMesh cube = testing::UnitCube();
  for (const auto& t : cube.triangles) {
    for (std::uint32_t i : t) {
      const auto& v = cube.vertices[i];
      obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
    }
    obj += "f -3 -2 -1\n";
  }
  Result<TriangleMesh> mesh = ReadMesh(obj, MeshFormat::kObj, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  ASSERT_EQ(mesh->triangles.size(), 12u);
  EXPECT_EQ(mesh->triangles[5], (std::array<std::uint32_t, 3>{15, 16, 17}));
  EXPECT_NEAR(SurfaceArea(*mesh), 6.0, 1e-9);
}

TEST(ObjReaderTest, DropsDegenerateFacesAndIgnoresOtherStatements) {
  const std::string obj =
      "mtllib x.mtl\no thing\ng group\ns 1\nusemtl m\nv 0 0 0 1\nv 1 0 0\nv 0 1 0\r\n"
      "f 1 2 3\nf 1 1 2\nl 1 2\n";
  Result<TriangleMesh> mesh = ReadMesh(obj, MeshFormat::kObj, "mesh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->triangles.size(), 1u);
}

TEST(ObjReaderTest, FormatFromPath) {
  EXPECT_EQ(*MeshFormatFromPath("a/b/Model.OBJ"), MeshFormat::kObj);
  EXPECT_EQ(*MeshFormatFromPath("x.ply"), MeshFormat::kPly);
  EXPECT_EQ(*MeshFormatFromPath("x.Stl"), MeshFormat::kStl);
  Result<MeshFormat> bad = MeshFormatFromPath("x.dae");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "x.dae");
}

}  // namespace
}  // namespace graspd
