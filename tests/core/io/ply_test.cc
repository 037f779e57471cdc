// ReadPly / WritePly: the real bunny, hand-made files for every encoding and
// type, elements before and after the vertices, and round trips.
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::ExpectSameCloud;
using testing::IsInvalidArgument;

template <typename T>
void PutLittle(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}
template <typename T>
void PutBig(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = sizeof(T); i-- > 0;) out.push_back(b[i]);
}

// The vertex count the file's own header declares.
std::uint64_t DeclaredVertices(const std::string& bytes) {
  const std::size_t at = bytes.find("element vertex ");
  return at == std::string::npos ? 0 : std::stoull(bytes.substr(at + 15, 20));
}

TEST(PlyReaderTest, ReadsTheStanfordBunnyAndItsDecimations) {
  for (const char* name :
       {"bun_zipper.ply", "bun_zipper_res2.ply", "bun_zipper_res3.ply", "bun_zipper_res4.ply"}) {
    const auto path =
        testing::DataPath(std::string("meshes/stanford_bunny/reconstruction/") + name);
    GRASPD_REQUIRE_DATA(path);
    const std::string bytes = testing::ReadFileBytes(path);
    const Result<PointCloud> r = ReadPly(bytes);
    ASSERT_TRUE(r.ok()) << name << ": " << r.error().ToString();
    EXPECT_EQ(r->size(), DeclaredVertices(bytes)) << name;
    EXPECT_EQ(r->CountFinite(), r->size());
    // The zippered bunny is about 15 cm tall, in metres.
    float min_y = 1e9f, max_y = -1e9f;
    for (const auto& p : r->points) min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    EXPECT_NEAR(max_y - min_y, 0.15, 0.03) << name;
  }
  const std::string zipper = testing::ReadFileBytes(
      testing::DataPath("meshes/stanford_bunny/reconstruction/bun_zipper.ply"));
  EXPECT_EQ(DeclaredVertices(zipper), 35947u);
}

TEST(PlyReaderTest, RangeScanWithListElementAfterVertices) {
  const auto path = testing::DataPath("meshes/stanford_bunny/data/bun000.ply");
  GRASPD_REQUIRE_DATA(path);
  const std::string bytes = testing::ReadFileBytes(path);
  const Result<PointCloud> r = ReadPly(bytes);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->size(), DeclaredVertices(bytes));
  EXPECT_EQ(r->size(), 40256u);
}

TEST(PlyReaderTest, BigEndianWithUcharColoursAndTypeAliases) {
  std::string f =
      "ply\nformat binary_big_endian 1.0\ncomment hand made\nelement vertex 2\n"
      "property float64 x\nproperty int16 y\nproperty float32 z\nproperty uint8 red\n"
      "property uchar green\nproperty uchar blue\nproperty int8 a\nproperty uint16 b2\n"
      "property int32 c\nproperty uint32 d\nproperty short e\nproperty ushort f\n"
      "property int g\nproperty uint h\nproperty char i\nproperty double j\nend_header\n";
  for (int v = 0; v < 2; ++v) {
    PutBig(f, 1.5 + v);
    PutBig(f, static_cast<std::int16_t>(-300 + v));
    PutBig(f, 0.25f * v);
    f.push_back(static_cast<char>(200 + v));
    f.push_back(static_cast<char>(10));
    f.push_back(static_cast<char>(255));
    f.push_back(static_cast<char>(-1));
    PutBig(f, std::uint16_t{1}), PutBig(f, std::int32_t{2}), PutBig(f, std::uint32_t{3});
    PutBig(f, std::int16_t{4}), PutBig(f, std::uint16_t{5}), PutBig(f, std::int32_t{6});
    PutBig(f, std::uint32_t{7});
    f.push_back(8);
    PutBig(f, 9.0);
  }
  const Result<PointCloud> r = ReadPly(f);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[0], Eigen::Vector3f(1.5f, -300.f, 0.f));
  EXPECT_EQ(r->points[1], Eigen::Vector3f(2.5f, -299.f, 0.25f));
  ASSERT_TRUE(r->has_colors());
  EXPECT_EQ(r->colors[1], (Rgb{201, 10, 255}));
  EXPECT_FALSE(r->has_normals());
}

TEST(PlyReaderTest, AsciiFacesBeforeAndAfterVerticesAndListInsideVertex) {
  const std::string f =
      "ply\r\nformat ascii 1.0\r\nelement face 2\r\nproperty list uchar int vertex_indices\r\n"
      "property float quality\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
      "property list uint8 float weights\r\nproperty float z\r\nproperty float nx\r\n"
      "property float ny\r\nproperty float nz\r\nelement edge 1\r\nproperty int a\r\n"
      "end_header\r\n"
      "3 0 1 2 0.5\r\n4 0 1 2 0 1.5\r\n"
      "1 2 0 3 0 0 1\r\n4 5 2 9 9 6 1 0 0\r\n7 8 1 7 9 0 1 0\r\n"
      "0 1\r\n";
  const Result<PointCloud> r = ReadPly(f);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ(r->points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(r->points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(r->points[2], Eigen::Vector3f(7, 8, 9));
  ASSERT_TRUE(r->has_normals());
  EXPECT_EQ(r->normals[1], Eigen::Vector3f(1, 0, 0));
}

TEST(PlyReaderTest, BinaryLittleEndianFacesBeforeVerticesAndFloatColours) {
  std::string f =
      "ply\nformat binary_little_endian 1.0\nelement face 2\n"
      "property list uchar uint vertex_indices\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nproperty float red\nproperty float green\n"
      "property float blue\nend_header\n";
  f.push_back(3);
  for (std::uint32_t i : {0u, 1u, 0u}) PutLittle(f, i);
  f.push_back(0);  // an empty list
  for (int v = 0; v < 2; ++v) {
    for (float x : {1.f + v, 2.f, 3.f, 1.f, 0.5f, 0.f}) PutLittle(f, x);
  }
  const Result<PointCloud> r = ReadPly(f);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ(r->points[1], Eigen::Vector3f(2, 2, 3));
  EXPECT_EQ(r->colors[0], (Rgb{255, 128, 0}));
}

TEST(PlyReaderTest, ErrorsNameThePrefix) {
  EXPECT_TRUE(IsInvalidArgument(ReadPly("ply\nformat ascii 1.0\nelement vertex 1\n"
                                        "property float x\nproperty float y\nend_header\n1 2\n",
                                        "req.cloud"),
                                "req.cloud"));
  const Result<PointCloud> no_vertex =
      ReadPly("ply\nformat ascii 1.0\nelement face 0\nproperty int a\nend_header\n");
  EXPECT_TRUE(IsInvalidArgument(no_vertex, "cloud_file"));
  EXPECT_NE(no_vertex.error().message.find("vertex"), std::string::npos);
}

class PlyRoundTripTest : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(PlyRoundTripTest, KeepsPointsColoursAndNormals) {
  for (const bool colors : {false, true}) {
    for (const bool normals : {false, true}) {
      PointCloud cloud = testing::MakeTestCloud(9, 4, colors, normals);
      const Result<PointCloud> back = ReadPly(WritePly(cloud, GetParam()));
      ASSERT_TRUE(back.ok()) << back.error().ToString();
      // PLY has no organization: the reader returns an unorganized cloud.
      cloud.width = static_cast<std::uint32_t>(cloud.size());
      cloud.height = 1;
      ExpectSameCloud(cloud, *back);
    }
  }
}

TEST_P(PlyRoundTripTest, KeepsTheBunny) {
  const auto path = testing::DataPath("meshes/stanford_bunny/reconstruction/bun_zipper.ply");
  GRASPD_REQUIRE_DATA(path);
  const Result<PointCloud> bunny = ReadPly(testing::ReadFileBytes(path));
  ASSERT_TRUE(bunny.ok());
  const Result<PointCloud> back = ReadPly(WritePly(*bunny, GetParam()));
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ExpectSameCloud(*bunny, *back);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PlyRoundTripTest,
                         ::testing::Values(PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian),
                         [](const auto& param_info) {
                           return std::string(param_info.param == PlyEncoding::kAscii
                                                  ? "Ascii"
                                                  : "BinaryLittleEndian");
                         });

}  // namespace
}  // namespace graspd
