// Method (3), horizontal planar: the dominant plane normal to up_F.
#include <gtest/gtest.h>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::AngleBetweenDeg;
using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

// A wall (y = 0.3, 50 x 50 cm) larger than the table in front of it (z = 0,
// 40 x 25 cm): the dominant plane is the wall, the horizontal one the table.
PointCloud WallAndTable() {
  NoisyPoints scene(41);
  scene.AddRectangle({0, 0.3, 0.3}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.5, 0.5,
                     0.005);
  scene.AddRectangle({0, 0.15, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.4, 0.25,
                     0.005);
  return scene.Cloud();
}

SegmentationContext Context(bool with_up) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  if (with_up) context.up_F = kUp_F;
  return context;
}

TEST(HorizontalPlaneSegmenter, WithUpFindsTheTableNotTheLargerWall) {
  const auto segment =
      SegmentObject(WallAndTable(), SegmentationMethod::kHorizontalPlanar, Context(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, kUp_F), 2.0);
  EXPECT_NEAR(segment->plane->d, 0.0, 0.003);
  ASSERT_GT(segment->points.size(), 2000u);
  for (const Eigen::Vector3f& p : segment->points.points) ASSERT_LT(std::abs(p.z()), 0.011);
}

TEST(HorizontalPlaneSegmenter, WithoutUpFallsBackToTheDominantPlane) {
  const auto segment =
      SegmentObject(WallAndTable(), SegmentationMethod::kHorizontalPlanar, Context(false), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, -Eigen::Vector3d::UnitY()), 2.0);
}

TEST(HorizontalPlaneSegmenter, OnlyAWallIsNoHorizontalPlane) {
  NoisyPoints scene(42);
  scene.AddRectangle({0, 0.3, 0.3}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.5, 0.5,
                     0.005);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kHorizontalPlanar, Context(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_TRUE(segment->points.empty());
  EXPECT_NE(segment->reason.find("no horizontal plane"), std::string::npos) << segment->reason;
}

// The GPD table seen obliquely: told which way is up (here the PCL oracle's
// table normal tilted by 8°, as an IMU would give it), the method finds the
// table and agrees with PCL's SACSegmentation within 2°.
TEST(HorizontalPlaneSegmenter, RealTableWithAnApproximateUp) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud cloud = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  const testing::PclPlane oracle =
      testing::PclRansacPlane(testing::PclVoxel(testing::ToPcl(cloud.points), 0.004f), 0.01);
  const Eigen::Vector3d up =
      Eigen::AngleAxisd(8.0 * std::numbers::pi / 180.0, oracle.normal.unitOrthogonal()) *
      oracle.normal.normalized();
  SegmentationContext context;
  context.up_F = up;
  const auto segment = SegmentObject(cloud, SegmentationMethod::kHorizontalPlanar, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(testing::AngleDeg(segment->plane->normal, oracle.normal), 2.0);
}

}  // namespace
}  // namespace graspd
