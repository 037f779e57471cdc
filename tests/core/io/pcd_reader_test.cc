// ReadPcd on hand-made files: every encoding, field type and layout quirk.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "core/io/lzf.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::IsInvalidArgument;

template <typename T>
void Put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// Two points: x y z as F8, a 3-element "fpfh" to skip, rgba U4, normals F4.
const char* const kHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z fpfh rgba normal_x normal_y normal_z\n"
    "SIZE 8 8 8 4 4 4 4 4\nTYPE F F F F U F F F\nCOUNT 1 1 1 3 1 1 1 1\n"
    "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ";

struct Pt {
  double x, y, z;
  float fpfh[3];
  std::uint32_t rgba;
  float n[3];
};
const Pt kPoints[2] = {{0.5, -1.25, 2.0, {9, 9, 9}, 0xFF102030u, {0, 0, 1}},
                       {1e-3, 7.0, -3.5, {1, 2, 3}, 0x00FFEE01u, {1, 0, 0}}};

void ExpectTwoPoints(const Result<PointCloud>& r) {
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  const PointCloud& c = *r;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.width, 2u);
  EXPECT_FALSE(c.organized());
  ASSERT_TRUE(c.has_colors());
  ASSERT_TRUE(c.has_normals());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(c.points[i],
              Eigen::Vector3f(static_cast<float>(kPoints[i].x), static_cast<float>(kPoints[i].y),
                              static_cast<float>(kPoints[i].z)));
    EXPECT_EQ(c.normals[i], Eigen::Vector3f(kPoints[i].n[0], kPoints[i].n[1], kPoints[i].n[2]));
  }
  EXPECT_EQ(c.colors[0], (Rgb{0x10, 0x20, 0x30}));
  EXPECT_EQ(c.colors[1], (Rgb{0xFF, 0xEE, 0x01}));
}

TEST(PcdReaderTest, AsciiWithDoublesArrayFieldAndNormals) {
  const std::string body =
      "0.5 -1.25 2 9 9 9 4279246896 0 0 1\n"
      "\n"  // blank lines are skipped
      "0.001 7 -3.5 1 2 3 16772609 1 0 0\n";
  ExpectTwoPoints(ReadPcd(std::string(kHeader) + "ascii\n" + body));
}

TEST(PcdReaderTest, BinaryWithDoublesArrayFieldAndNormals) {
  std::string file = std::string(kHeader) + "binary\n";
  for (const Pt& p : kPoints) {
    Put(file, p.x), Put(file, p.y), Put(file, p.z);
    for (float f : p.fpfh) Put(file, f);
    Put(file, p.rgba);
    for (float f : p.n) Put(file, f);
  }
  ExpectTwoPoints(ReadPcd(file));
}

TEST(PcdReaderTest, BinaryCompressedStoresFieldsOneAfterAnother) {
  std::string soa;
  for (const Pt& p : kPoints) Put(soa, p.x);
  for (const Pt& p : kPoints) Put(soa, p.y);
  for (const Pt& p : kPoints) Put(soa, p.z);
  for (const Pt& p : kPoints) {
    for (float f : p.fpfh) Put(soa, f);
  }
  for (const Pt& p : kPoints) Put(soa, p.rgba);
  for (int k = 0; k < 3; ++k) {
    for (const Pt& p : kPoints) Put(soa, p.n[k]);
  }
  const std::string packed = io_internal::LzfCompress(soa);
  std::string file = std::string(kHeader) + "binary_compressed\n";
  Put(file, static_cast<std::uint32_t>(packed.size()));
  Put(file, static_cast<std::uint32_t>(soa.size()));
  ExpectTwoPoints(ReadPcd(file + packed));
}

TEST(PcdReaderTest, AsciiFloatRgbInEitherSpelling) {
  // PCL writes float "rgb" as its integer bit pattern; others write the float.
  const float packed = std::bit_cast<float>(0x00A0B0C0u);
  char as_float[64];
  std::snprintf(as_float, sizeof as_float, "%.9g", packed);
  const std::string file = std::string(
                               "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n"
                               "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 10531008\n4 5 6 ") +
                           as_float + "\n";
  const Result<PointCloud> r = ReadPcd(file);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->colors[0], (Rgb{0xA0, 0xB0, 0xC0}));
  EXPECT_EQ(r->colors[1], (Rgb{0xA0, 0xB0, 0xC0}));
}

TEST(PcdReaderTest, AsciiKeepsNanAndOrganization) {
  const Result<PointCloud> r = ReadPcd(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA ascii\n"
      "1 2 3\nnan nan nan\n-nan 0 0\r\n+4.5 -0 1e-40\n");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->organized());
  EXPECT_EQ(r->width, 2u);
  EXPECT_EQ(r->height, 2u);
  EXPECT_EQ(r->CountFinite(), 2u);
  EXPECT_TRUE(std::isnan(r->points[2].x()));
  EXPECT_EQ(r->points[3].x(), 4.5f);
  EXPECT_GT(r->points[3].z(), 0.f);  // subnormal, not rejected
  EXPECT_FALSE(r->has_colors());
}

TEST(PcdReaderTest, OldHeaderWithoutCountOrWidth) {
  const Result<PointCloud> r =
      ReadPcd("COLUMNS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->width, 1u);
  EXPECT_EQ(r->points[0], Eigen::Vector3f(1, 2, 3));
}

TEST(PcdReaderTest, ErrorsNameThePrefixAndTheLine) {
  const Result<PointCloud> r =
      ReadPcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nDATA ascii\n1.5 2.5 3.5\n1 2\n",
              "scene.file");
  EXPECT_TRUE(IsInvalidArgument(r, "scene.file"));
  EXPECT_NE(r.error().message.find("data line 7"), std::string::npos) << r.error().message;
  const Result<PointCloud> bad_type =
      ReadPcd("FIELDS x y z\nSIZE 4 4 4\nTYPE F U F\nWIDTH 1\nDATA ascii\n1 2 3\n");
  EXPECT_TRUE(IsInvalidArgument(bad_type, "cloud_file"));
  EXPECT_NE(bad_type.error().message.find("'y'"), std::string::npos);
}

}  // namespace
}  // namespace graspd
