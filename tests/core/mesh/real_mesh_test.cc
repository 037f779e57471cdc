// The shared real meshes: counts checked against independent counts of the
// files' own statements / header, areas against plausible physical sizes.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::DataPath;
using testing::ReadFileBytes;

std::size_t CountLinesStartingWith(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

std::size_t CountOccurrences(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

Result<TriangleMesh> ReadPath(const std::filesystem::path& path) {
  Result<MeshFormat> format = MeshFormatFromPath(path.string());
  if (!format.ok()) return format.error();
  return ReadMesh(ReadFileBytes(path), *format, path.filename().string());
}

TEST(RealMeshTest, YcbTexturedSimpleObjs) {
  const auto dir = DataPath("meshes/ycb");
  GRASPD_REQUIRE_DATA(dir);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto path = entry.path() / "textured_simple_reoriented.obj";
    if (!std::filesystem::exists(path)) continue;
    ++files;
    const std::string text = ReadFileBytes(path);
    Result<TriangleMesh> mesh = ReadMesh(text, MeshFormat::kObj, "mesh");
    ASSERT_TRUE(mesh.ok()) << path << ": " << mesh.error().ToString();
    EXPECT_EQ(mesh->vertices.size(), CountLinesStartingWith(text, "v ")) << path;
    EXPECT_EQ(mesh->triangles.size(), CountLinesStartingWith(text, "f ")) << path;
    const double area = SurfaceArea(*mesh);  // hand-held objects, in metres
    EXPECT_GT(area, 0.005) << path;
    EXPECT_LT(area, 0.5) << path;
  }
  EXPECT_GE(files, 6);
}

TEST(RealMeshTest, AirplaneStlsAsciiAndBinary) {
  const auto dir = DataPath("meshes/airplane_assembly/mini_fixedwing_02");
  GRASPD_REQUIRE_DATA(dir);
  for (const char* name : {"fuselage.stl", "wheel_left.stl", "aileron_left.stl", "propeller.stl",
                           "rudder.stl", "elevator.stl"}) {
    const std::string bytes = ReadFileBytes(dir / name);
    Result<TriangleMesh> mesh = ReadPath(dir / name);
    ASSERT_TRUE(mesh.ok()) << name << ": " << mesh.error().ToString();
    if (bytes.rfind("solid", 0) == 0) {
      EXPECT_EQ(mesh->triangles.size(), CountOccurrences(bytes, "endfacet")) << name;
    } else {
      EXPECT_EQ(84 + 50 * mesh->triangles.size(), bytes.size()) << name;
    }
    const double area = SurfaceArea(*mesh);
    EXPECT_GT(area, 1e-5) << name;
    EXPECT_LT(area, 1.0) << name;
  }
}

TEST(RealMeshTest, StanfordBunnyFaceCountMatchesHeader) {
  const auto path = DataPath("meshes/stanford_bunny/reconstruction/bun_zipper.ply");
  GRASPD_REQUIRE_DATA(path);
  Result<TriangleMesh> mesh = ReadPath(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->vertices.size(), 35947u);
  EXPECT_EQ(mesh->triangles.size(), 69451u);  // "element face 69451", all triangles
  EXPECT_NEAR(SurfaceArea(*mesh), 0.057, 0.01);
}

TEST(RealMeshTest, ManipNetCup) {
  const auto path = DataPath("glove/manipnet/objects/cup1.obj");
  GRASPD_REQUIRE_DATA(path);
  const std::string text = ReadFileBytes(path);
  Result<TriangleMesh> mesh = ReadPath(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
  EXPECT_EQ(mesh->vertices.size(), CountLinesStartingWith(text, "v "));
  EXPECT_GE(mesh->triangles.size(), CountLinesStartingWith(text, "f "));
}

}  // namespace
}  // namespace graspd
