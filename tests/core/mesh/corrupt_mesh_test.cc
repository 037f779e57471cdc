// Malformed meshes give INVALID_ARGUMENT naming the field prefix, never a
// crash or a huge allocation; every prefix of valid files is tried too.
#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/core/mesh/mesh_test_util.h"

namespace graspd {
namespace {

void ExpectInvalid(const std::string& bytes, MeshFormat format, const std::string& why) {
  Result<TriangleMesh> mesh = ReadMesh(bytes, format, "parts[0].mesh");
  ASSERT_FALSE(mesh.ok()) << why;
  EXPECT_EQ(mesh.error().code, ErrorCode::kInvalidArgument) << why;
  EXPECT_EQ(mesh.error().field, "parts[0].mesh") << why;
  EXPECT_FALSE(mesh.error().message.empty()) << why;
}

const char kPlyHeader[] =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(CorruptMeshTest, ObjBadIndices) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  ExpectInvalid(v + "f 1 2 4\n", MeshFormat::kObj, "index past the end");
  ExpectInvalid(v + "f 0 1 2\n", MeshFormat::kObj, "index 0");
  ExpectInvalid(v + "f -4 -2 -1\n", MeshFormat::kObj, "negative index before the first vertex");
  ExpectInvalid(v + "f 1 2\n", MeshFormat::kObj, "two-vertex face");
  ExpectInvalid(v + "f 1 x 3\n", MeshFormat::kObj, "non-numeric index");
  ExpectInvalid(v + "f 1 2 99999999999999999999\n", MeshFormat::kObj, "overflowing index");
  ExpectInvalid("v 0 0\nf 1 1 1\n", MeshFormat::kObj, "short vertex");
  ExpectInvalid("v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::kObj, "NaN vertex");
  ExpectInvalid(v, MeshFormat::kObj, "no faces");
  ExpectInvalid("", MeshFormat::kObj, "empty");
}

TEST(CorruptMeshTest, PlyHugeCountsAndBadIndices) {
  std::string huge = kPlyHeader;
  huge.replace(huge.find("vertex 3"), 8, "vertex 1000000000000");
  ExpectInvalid(huge + "0 0 0\n", MeshFormat::kPly, "huge vertex count");
  std::string huge_faces = kPlyHeader;
  huge_faces.replace(huge_faces.find("face 1"), 6, "face 4000000000");
  ExpectInvalid(huge_faces + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::kPly, "huge faces");
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  ExpectInvalid(kPlyHeader + verts + "3 0 1 3\n", MeshFormat::kPly, "index past the end");
  ExpectInvalid(kPlyHeader + verts + "3 0 1 -1\n", MeshFormat::kPly, "negative index");
  ExpectInvalid(kPlyHeader + verts + "2 0 1\n", MeshFormat::kPly, "two-vertex face");
  ExpectInvalid(kPlyHeader + verts + "200 0 1 2\n", MeshFormat::kPly, "list longer than data");
  ExpectInvalid(std::string(kPlyHeader).substr(0, 60) + "\nend_header\n", MeshFormat::kPly,
                "no face element");
  ExpectInvalid("plx\n", MeshFormat::kPly, "bad magic");
}

TEST(CorruptMeshTest, StlTruncatedAndHugeCounts) {
  const std::string binary = testing::BinaryStl(testing::UnitCube());
  ExpectInvalid(binary.substr(0, binary.size() - 7), MeshFormat::kStl, "truncated binary");
  std::string huge = binary;
  huge[80] = huge[81] = huge[82] = huge[83] = '\xff';
  ExpectInvalid(huge, MeshFormat::kStl, "huge triangle count");
  ExpectInvalid(std::string(84, '\0'), MeshFormat::kStl, "zero triangles");
  ExpectInvalid("abc", MeshFormat::kStl, "too short");
  const std::string ascii = testing::AsciiStl(testing::UnitSquare());
  ExpectInvalid(ascii.substr(0, ascii.find("endloop")), MeshFormat::kStl, "ascii ends in facet");
  ExpectInvalid("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nendloop\nendfacet\n",
                MeshFormat::kStl, "short ascii vertex");
  ExpectInvalid("solid x\nbanana\n", MeshFormat::kStl, "unknown keyword");
  ExpectInvalid("solid x\nendsolid x\n", MeshFormat::kStl, "no facets");
}

// Every truncation of every valid encoding either parses or fails cleanly.
TEST(CorruptMeshTest, EveryPrefixFailsCleanlyOrParses) {
  const TriangleMesh cube = testing::UnitCube();
  const std::pair<std::string, MeshFormat> files[] = {
      {testing::BinaryStl(cube), MeshFormat::kStl},
      {testing::AsciiStl(cube), MeshFormat::kStl},
      {std::string(kPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::kPly},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf -1 -2 -3\n", MeshFormat::kObj}};
  for (const auto& [bytes, format] : files) {
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      Result<TriangleMesh> mesh = ReadMesh(bytes.substr(0, n), format, "m");
      if (!mesh.ok()) {
        EXPECT_EQ(mesh.error().code, ErrorCode::kInvalidArgument);
        continue;
      }
      for (const auto& t : mesh->triangles) {
        for (std::uint32_t i : t) EXPECT_LT(i, mesh->vertices.size());
      }
    }
  }
}

}  // namespace
}  // namespace graspd
