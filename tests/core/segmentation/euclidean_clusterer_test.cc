#include "core/segmentation/euclidean_clusterer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/segmentation/support_plane_estimator.h"
#include "core/segmentation/voxel_downsampler.h"
#include "core/segmentation/workspace_crop.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

std::vector<Eigen::Vector3f> Row(float x0, int n, float step) {
  std::vector<Eigen::Vector3f> v;
  for (int i = 0; i < n; ++i) v.emplace_back(x0 + i * step, 0.f, 0.f);
  return v;
}

TEST(EuclideanClustererTest, SplitsAtGapsWiderThanTolerance) {
  auto pts = Row(0.0f, 10, 0.015f);           // 0 .. 0.135, steps below 2 cm
  auto far = Row(0.135f + 0.025f, 5, 0.01f);  // 2.5 cm gap: a second cluster
  pts.insert(pts.end(), far.begin(), far.end());
  auto clusters = ExtractEuclideanClusters(pts, {0.02, 1, 100});
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size(), 10u);
  EXPECT_EQ(clusters[1].size(), 5u);
  EXPECT_EQ(clusters[1].front(), 10u);
}

TEST(EuclideanClustererTest, ChainsAcrossCellsAndFiltersBySize) {
  // Steps of 1.9 cm cross a cell boundary on every step and stay connected.
  auto pts = Row(-0.3f, 30, 0.019f);
  pts.emplace_back(5.f, 5.f, 5.f);  // a singleton
  auto clusters = ExtractEuclideanClusters(pts, {0.02, 2, 1000});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size(), 30u);
  EXPECT_TRUE(ExtractEuclideanClusters(pts, {0.02, 2, 20}).empty());
  EXPECT_TRUE(ExtractEuclideanClusters({}, {0.02, 1, 10}).empty());
}

TEST(EuclideanClustererTest, DiagonalNeighboursTwoCellsAwayConnect) {
  // 1.95 cm apart along the diagonal: more than one cell of side tol/sqrt(3) away.
  const float s = 0.0195f / std::sqrt(3.0f);
  auto clusters = ExtractEuclideanClusters({{0, 0, 0}, {s, s, s}}, {0.02, 1, 10});
  ASSERT_EQ(clusters.size(), 1u);
}

// Same clusters as PCL's EuclideanClusterExtraction on what stands above the
// table of a real scene.
TEST(EuclideanClustererTest, MatchesPclOnRealScene) {
  const char* rel = "clouds/pcl/table_scene_mug_stereo_textured.pcd";
  GRASPD_REQUIRE_DATA(testing::DataPath(rel));
  PointCloud cloud = testing::LoadDataCloud(rel);
  auto pts = VoxelDownsample(CropToWorkspace(cloud, std::nullopt), 0.005f).points;
  auto plane = EstimateSupportPlane(pts, {}, Eigen::Vector3d::Zero());
  ASSERT_TRUE(plane.has_value());
  std::vector<Eigen::Vector3f> off_plane;
  for (const auto& p : pts.points) {
    if (std::abs(plane->plane.SignedDistance(p.cast<double>())) > 0.01) off_plane.push_back(p);
  }
  auto ours = ExtractEuclideanClusters(off_plane, {0.02, 20, 1u << 30});
  auto theirs = testing::PclClusters(testing::ToPcl(off_plane), 0.02, 20);
  ASSERT_EQ(ours.size(), theirs.size());
  std::vector<std::size_t> a, b;
  for (const auto& c : ours) a.push_back(c.size());
  for (const auto& c : theirs) b.push_back(c.indices.size());
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace graspd
