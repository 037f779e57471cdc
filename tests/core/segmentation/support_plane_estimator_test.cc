#include "core/segmentation/support_plane_estimator.h"

#include <gtest/gtest.h>

#include <random>

#include "core/segmentation/voxel_downsampler.h"
#include "core/segmentation/workspace_crop.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

// A horizontal table (z = 0.7, 40x40 cm) beside a larger vertical wall (x = 1)
// rising from 5 cm above the table's level.
SampledPoints TableAndWall() {
  SampledPoints s;
  std::uint32_t i = 0;
  for (int a = 0; a < 40; ++a) {
    for (int b = 0; b < 40; ++b) s.push_back({a * 0.01f, b * 0.01f, 0.7f}, i++);
  }
  for (int a = 0; a < 60; ++a) {
    for (int b = 0; b < 60; ++b) s.push_back({1.0f, a * 0.01f, 0.75f + b * 0.01f}, i++);
  }
  return s;
}

TEST(SupportPlaneEstimatorTest, FindsLargestPlaneAndOrientsTowardsViewpoint) {
  SupportPlaneConfig cfg;
  auto r = EstimateSupportPlane(TableAndWall(), cfg, Eigen::Vector3d(0, 0, 0));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(std::abs(r->plane.normal.x()), 1.0, 1e-6);  // the wall has more points
  EXPECT_GT(r->plane.SignedDistance(Eigen::Vector3d::Zero()), 0.0);
  EXPECT_EQ(r->inliers.size(), 3600u);
}

TEST(SupportPlaneEstimatorTest, GravityConstraintSelectsTheTable) {
  SupportPlaneConfig cfg;
  cfg.gravity = Eigen::Vector3d(0, 0, 1);  // gravity along +z: the table normal is -z
  auto r = EstimateSupportPlane(TableAndWall(), cfg, Eigen::Vector3d(0, 0, 0));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->plane.normal.z(), -1.0, 1e-6);
  EXPECT_NEAR(r->plane.d, 0.7, 1e-6);
  EXPECT_EQ(r->inliers.size(), 1600u);
}

TEST(SupportPlaneEstimatorTest, DegenerateInputGivesNoPlane) {
  SampledPoints line;
  for (std::uint32_t i = 0; i < 20; ++i) line.push_back({i * 0.01f, 0, 0}, i);
  EXPECT_FALSE(EstimateSupportPlane(line, {}, Eigen::Vector3d::Zero()).has_value());
  EXPECT_FALSE(EstimateSupportPlane(SampledPoints{}, {}, Eigen::Vector3d::Zero()).has_value());
}

TEST(SupportPlaneEstimatorTest, DeterministicForASeed) {
  const auto pts = TableAndWall();
  auto a = EstimateSupportPlane(pts, {}, Eigen::Vector3d::Zero());
  auto b = EstimateSupportPlane(pts, {}, Eigen::Vector3d::Zero());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->plane.normal, b->plane.normal);
  EXPECT_EQ(a->inliers, b->inliers);
}

TEST(SupportPlaneEstimatorTest, AgreesWithPclRansacOnRealClouds) {
  for (const char* rel :
       {"clouds/gpd/table_mug.pcd", "clouds/pcl/table_scene_mug_stereo_textured.pcd"}) {
    SCOPED_TRACE(rel);
    GRASPD_REQUIRE_DATA(testing::DataPath(rel));
    PointCloud cloud = testing::LoadDataCloud(rel);
    AxisAlignedBox roi;
    roi.max_m.z() = 1.5;  // the table region, as in PCL's own tutorials on this scene
    auto pts = VoxelDownsample(CropToWorkspace(cloud, roi), 0.005f).points;
    auto ours = EstimateSupportPlane(pts, {}, Eigen::Vector3d::Zero());
    ASSERT_TRUE(ours.has_value());
    auto theirs = testing::PclRansacPlane(testing::ToPcl(pts.points), 0.01);
    EXPECT_LT(testing::AngleDeg(ours->plane.normal, theirs.normal), 3.0);
    const double ratio = static_cast<double>(ours->inliers.size()) / theirs.inliers->indices.size();
    EXPECT_NEAR(ratio, 1.0, 0.1);
  }
}

}  // namespace
}  // namespace graspd
