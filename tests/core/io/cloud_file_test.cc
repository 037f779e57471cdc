// ReadFileToString, CloudFormatFromPath and ReadCloudFile's dispatch.
#include "core/io/cloud_file.h"

#include <string>

#include <gtest/gtest.h>

#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::IsInvalidArgument;

TEST(CloudFormatFromPathTest, PicksByExtensionIgnoringCase) {
  ASSERT_TRUE(CloudFormatFromPath("a/b/scene.pcd").ok());
  EXPECT_EQ(*CloudFormatFromPath("a/b/scene.pcd"), CloudFileFormat::kPcd);
  EXPECT_EQ(*CloudFormatFromPath("SCENE.PCD"), CloudFileFormat::kPcd);
  EXPECT_EQ(*CloudFormatFromPath("./mesh.v2.Ply"), CloudFileFormat::kPly);
  EXPECT_TRUE(IsInvalidArgument(CloudFormatFromPath("cloud.xyz"), "cloud.xyz"));
  EXPECT_TRUE(IsInvalidArgument(CloudFormatFromPath("noextension"), "noextension"));
  EXPECT_TRUE(IsInvalidArgument(CloudFormatFromPath("dir.pcd/file"), "dir.pcd/file"));
}

TEST(ReadFileToStringTest, ReadsWholeFilesAndReportsThePath) {
  const auto path = testing::DataPath("clouds/pcl/milk.pcd");
  GRASPD_REQUIRE_DATA(path);
  const Result<std::string> bytes = ReadFileToString(path.string());
  ASSERT_TRUE(bytes.ok()) << bytes.error().ToString();
  EXPECT_EQ(*bytes, testing::ReadFileBytes(path));
  EXPECT_TRUE(IsInvalidArgument(ReadFileToString("/nonexistent/x.pcd"), "/nonexistent/x.pcd"));
  EXPECT_TRUE(IsInvalidArgument(ReadFileToString("/tmp"), "/tmp"));
}

TEST(ReadCloudFileTest, DispatchesOnFormat) {
  const PointCloud cloud = testing::MakeTestCloud(3, 2, true, false);
  const Result<PointCloud> pcd =
      ReadCloudFile(WritePcd(cloud, PcdEncoding::kBinary), CloudFileFormat::kPcd);
  ASSERT_TRUE(pcd.ok());
  testing::ExpectSameCloud(cloud, *pcd);
  const Result<PointCloud> ply =
      ReadCloudFile(WritePly(cloud, PlyEncoding::kAscii), CloudFileFormat::kPly);
  ASSERT_TRUE(ply.ok());
  EXPECT_EQ(ply->size(), 6u);
  // The wrong reader for the bytes is a clear error, not garbage.
  EXPECT_TRUE(IsInvalidArgument(
      ReadCloudFile(WritePly(cloud, PlyEncoding::kAscii), CloudFileFormat::kPcd, "upload"),
      "upload"));
  EXPECT_TRUE(IsInvalidArgument(
      ReadCloudFile(WritePcd(cloud, PcdEncoding::kAscii), CloudFileFormat::kPly), "cloud_file"));
}

}  // namespace
}  // namespace graspd
