// PCL as the oracle: our readers agree with PCL bit for bit on the real data,
// and PCL reads what our writers write. The only test that links PCL.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::SameFloat;

struct Expect {
  bool colors = false, normals = false;
};

template <typename PointT>
std::string ColorsOf(const PointCloud& ours, std::size_t i, const PointT& q) {
  if constexpr (requires { q.r; }) {
    if (ours.has_colors()) {
      const Rgb& c = ours.colors[i];
      return " colours ours " + std::to_string(c.r) + "," + std::to_string(c.g) + "," +
             std::to_string(c.b) + " PCL " + std::to_string(q.r) + "," + std::to_string(q.g) + "," +
             std::to_string(q.b);
    }
  }
  return "";
}

template <typename PointT>
void ExpectMatchesPcl(const pcl::PointCloud<PointT>& pcl_cloud, const PointCloud& ours, Expect e) {
  ASSERT_EQ(ours.width, pcl_cloud.width);
  ASSERT_EQ(ours.height, pcl_cloud.height);
  ASSERT_EQ(ours.size(), pcl_cloud.size());
  ASSERT_EQ(ours.has_colors(), e.colors);
  ASSERT_EQ(ours.has_normals(), e.normals);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < ours.size() && mismatches < 5; ++i) {
    const PointT& q = pcl_cloud[i];
    const auto& p = ours.points[i];
    bool same = SameFloat(p.x(), q.x) && SameFloat(p.y(), q.y) && SameFloat(p.z(), q.z);
    if constexpr (requires { q.r; }) {
      if (e.colors) same = same && ours.colors[i] == (Rgb{q.r, q.g, q.b});
    }
    if constexpr (requires { q.normal_x; }) {
      if (e.normals) {
        const auto& n = ours.normals[i];
        same = same && SameFloat(n.x(), q.normal_x) && SameFloat(n.y(), q.normal_y) &&
               SameFloat(n.z(), q.normal_z);
      }
    }
    if (!same) {
      ++mismatches;
      ADD_FAILURE() << "point " << i << ": ours (" << p.transpose() << "), PCL (" << q.x << " "
                    << q.y << " " << q.z << ")" << ColorsOf(ours, i, q);
    }
  }
}

template <typename PointT>
void ExpectPcdMatchesPcl(const std::string& relative, Expect e, std::size_t expected_size) {
  const auto path = testing::DataPath(relative);
  GRASPD_REQUIRE_DATA(path);
  pcl::PointCloud<PointT> reference;
  ASSERT_EQ(pcl::io::loadPCDFile<PointT>(path.string(), reference), 0) << relative;
  const Result<PointCloud> ours = ReadPcd(testing::ReadFileBytes(path));
  ASSERT_TRUE(ours.ok()) << relative << ": " << ours.error().ToString();
  EXPECT_EQ(ours->size(), expected_size);
  ExpectMatchesPcl(reference, *ours, e);
}

TEST(PclOracleTest, CompressedOrganizedStereoScene) {
  ExpectPcdMatchesPcl<pcl::PointXYZRGBA>("clouds/pcl/table_scene_mug_stereo_textured.pcd",
                                         {.colors = true}, 640 * 480);
}
TEST(PclOracleTest, CompressedOrganizedOpenNiFrame) {
  ExpectPcdMatchesPcl<pcl::PointXYZRGBA>(
      "clouds/pcl/grabber_sequences/frame_20121214T142255.814212.pcd", {.colors = true}, 640 * 480);
}
TEST(PclOracleTest, AsciiXyzTableMug) {
  ExpectPcdMatchesPcl<pcl::PointXYZ>("clouds/gpd/table_mug.pcd", {}, 104444);
}
TEST(PclOracleTest, AsciiXyzIntegerRgbKrylon) {
  ExpectPcdMatchesPcl<pcl::PointXYZRGB>("clouds/gpd/krylon.pcd", {.colors = true}, 4467);
}
TEST(PclOracleTest, CompressedMilk) {
  ExpectPcdMatchesPcl<pcl::PointXYZ>("clouds/pcl/milk.pcd", {}, 13704);
  ExpectPcdMatchesPcl<pcl::PointXYZRGBA>("clouds/pcl/milk_color.pcd", {.colors = true}, 13704);
}
TEST(PclOracleTest, CompressedChefWithNormals) {
  ExpectPcdMatchesPcl<pcl::PointNormal>("clouds/pcl/alignment_prerejective/chef.pcd",
                                        {.normals = true}, 5092);
}

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("graspd_io_" + std::to_string(::getpid()) + "_" + name);
}

void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(PclOracleTest, PclReadsOurPcdInEveryEncoding) {
  const auto path = testing::DataPath("clouds/pcl/table_scene_mug_stereo_textured.pcd");
  GRASPD_REQUIRE_DATA(path);
  const Result<PointCloud> ours = ReadPcd(testing::ReadFileBytes(path));
  ASSERT_TRUE(ours.ok());
  for (const PcdEncoding encoding :
       {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    const auto file = TempFile("scene.pcd");
    WriteFile(file, WritePcd(*ours, encoding));
    pcl::PointCloud<pcl::PointXYZRGB> reference;
    ASSERT_EQ(pcl::io::loadPCDFile(file.string(), reference), 0);
    std::filesystem::remove(file);
    SCOPED_TRACE("encoding " + std::to_string(static_cast<int>(encoding)));
    ExpectMatchesPcl(reference, *ours, {.colors = true});
  }
  // Normals too, through the chef model.
  const Result<PointCloud> chef = ReadPcd(
      testing::ReadFileBytes(testing::DataPath("clouds/pcl/alignment_prerejective/chef.pcd")));
  ASSERT_TRUE(chef.ok());
  const auto file = TempFile("chef.pcd");
  WriteFile(file, WritePcd(*chef, PcdEncoding::kBinaryCompressed));
  pcl::PointCloud<pcl::PointNormal> reference;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), reference), 0);
  std::filesystem::remove(file);
  ExpectMatchesPcl(reference, *chef, {.normals = true});
}

TEST(PclOracleTest, BunnyPlyMatchesPcl) {
  const auto path = testing::DataPath("meshes/stanford_bunny/reconstruction/bun_zipper.ply");
  GRASPD_REQUIRE_DATA(path);
  pcl::PointCloud<pcl::PointXYZ> reference;
  ASSERT_EQ(pcl::io::loadPLYFile(path.string(), reference), 0);
  const Result<PointCloud> ours = ReadPly(testing::ReadFileBytes(path));
  ASSERT_TRUE(ours.ok()) << ours.error().ToString();
  EXPECT_EQ(reference.size(), 35947u);
  ExpectMatchesPcl(reference, *ours, {});
}

TEST(PclOracleTest, PclReadsOurPly) {
  const PointCloud cloud = [] {
    PointCloud c = testing::MakeTestCloud(50, 1, true, false);
    for (auto& p : c.points) {
      if (!IsFinite(p)) p = Eigen::Vector3f(0.5f, 0.25f, 0.125f);  // PLY readers differ on NaN
    }
    return c;
  }();
  for (const PlyEncoding encoding : {PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian}) {
    const auto file = TempFile("cloud.ply");
    WriteFile(file, WritePly(cloud, encoding));
    pcl::PointCloud<pcl::PointXYZRGB> reference;
    ASSERT_EQ(pcl::io::loadPLYFile(file.string(), reference), 0);
    std::filesystem::remove(file);
    ExpectMatchesPcl(reference, cloud, {.colors = true});
  }
}

}  // namespace
}  // namespace graspd
