// WritePcd -> ReadPcd round trips in all three encodings.
#include <string>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::ExpectSameCloud;
using testing::MakeTestCloud;

class PcdRoundTripTest : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTripTest, KeepsPointsColoursNormalsAndOrganization) {
  for (const bool colors : {false, true}) {
    for (const bool normals : {false, true}) {
      const PointCloud cloud = MakeTestCloud(7, 5, colors, normals);
      const Result<PointCloud> back = ReadPcd(WritePcd(cloud, GetParam()));
      ASSERT_TRUE(back.ok()) << back.error().ToString();
      EXPECT_TRUE(back->organized());
      ExpectSameCloud(cloud, *back);
    }
  }
}

TEST_P(PcdRoundTripTest, KeepsUnorganizedAndEmptyClouds) {
  const PointCloud line = MakeTestCloud(40, 1, true, false);
  const Result<PointCloud> back = ReadPcd(WritePcd(line, GetParam()));
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ExpectSameCloud(line, *back);

  const Result<PointCloud> empty = ReadPcd(WritePcd(PointCloud{}, GetParam()));
  ASSERT_TRUE(empty.ok()) << empty.error().ToString();
  EXPECT_TRUE(empty->empty());
}

TEST_P(PcdRoundTripTest, KeepsTheRealOrganizedScene) {
  const auto path = testing::DataPath("clouds/pcl/table_scene_mug_stereo_textured.pcd");
  GRASPD_REQUIRE_DATA(path);
  const Result<PointCloud> original = ReadPcd(testing::ReadFileBytes(path));
  ASSERT_TRUE(original.ok()) << original.error().ToString();
  const std::string written = WritePcd(*original, GetParam());
  const Result<PointCloud> back = ReadPcd(written);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ExpectSameCloud(*original, *back);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdRoundTripTest,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed),
                         [](const auto& param_info) {
                           switch (param_info.param) {
                             case PcdEncoding::kAscii:
                               return std::string("Ascii");
                             case PcdEncoding::kBinary:
                               return std::string("Binary");
                             default:
                               return std::string("BinaryCompressed");
                           }
                         });

TEST(PcdWriterTest, CompressedIsSmallerForTheRealScene) {
  const auto path = testing::DataPath("clouds/pcl/table_scene_mug_stereo_textured.pcd");
  GRASPD_REQUIRE_DATA(path);
  const Result<PointCloud> cloud = ReadPcd(testing::ReadFileBytes(path));
  ASSERT_TRUE(cloud.ok());
  EXPECT_LT(WritePcd(*cloud, PcdEncoding::kBinaryCompressed).size(),
            WritePcd(*cloud, PcdEncoding::kBinary).size() * 3 / 4);
}

}  // namespace
}  // namespace graspd
