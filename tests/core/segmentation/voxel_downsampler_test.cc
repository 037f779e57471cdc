#include "core/segmentation/voxel_downsampler.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/segmentation/workspace_crop.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

SampledPoints Points(std::vector<Eigen::Vector3f> pts) {
  SampledPoints s;
  for (std::uint32_t i = 0; i < pts.size(); ++i) s.push_back(pts[i], i);
  return s;
}

TEST(VoxelDownsampleTest, AveragesPointsOfOneVoxelAndKeepsFirstSource) {
  auto r = VoxelDownsample(Points({{0.001f, 0.001f, 0.001f},
                                   {0.003f, 0.003f, 0.003f},
                                   {0.012f, 0.0f, 0.0f},
                                   {-0.001f, 0.0f, 0.0f}}),
                           0.01f);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_NEAR(r.points.points[0].x(), 0.002f, 1e-7);
  EXPECT_EQ(r.points.source_index[0], 0u);
  EXPECT_EQ(r.points.source_index[1], 2u);
  // -0.001 floors into voxel -1, not voxel 0.
  EXPECT_EQ(r.points.source_index[2], 3u);
}

TEST(VoxelDownsampleTest, DropsPointsBeyondTheKeyRange) {
  auto r = VoxelDownsample(Points({{0, 0, 0}, {1e5f, 0, 0}}), 0.005f);
  EXPECT_EQ(r.points.size(), 1u);
  EXPECT_EQ(r.dropped_out_of_range, 1u);
}

// PCL's VoxelGrid keys voxels the same way (floor(p / leaf)), so the voxel
// count matches exactly and the centroids match to float rounding.
TEST(VoxelDownsampleTest, MatchesPclVoxelGridOnRealCloud) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  PointCloud cloud = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  ASSERT_FALSE(cloud.empty());
  auto ours = VoxelDownsample(CropToWorkspace(cloud, std::nullopt), 0.005f);
  auto pcl_out = testing::PclVoxel(testing::ToPcl(cloud.points), 0.005f);
  ASSERT_EQ(ours.points.size(), pcl_out->size());
  // Same voxels: each of our centroids has a PCL centroid within float rounding.
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(pcl_out);
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  float worst = 0;
  for (const auto& p : ours.points.points) {
    tree->nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, idx, d2);
    worst = std::max(worst, d2[0]);
  }
  EXPECT_LT(std::sqrt(worst), 1e-5f);
}

}  // namespace
}  // namespace graspd
