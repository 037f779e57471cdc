// Method (1), planar: the dominant plane of any orientation.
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
using testing::NoisyPoints;

SegmentationContext SensorOnly() {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  return context;
}

TEST(PlanarSegmenter, TiltedPlaneAmongClutterHasItsNormalWithin2Degrees) {
  const Eigen::Vector3d normal =
      Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()) *
      Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  const Eigen::Vector3d center(0.0, 0.0, 0.3);
  NoisyPoints scene(7);
  scene.AddRectangle(center, u, v, 0.4, 0.4, 0.005);
  scene.AddUniform({-0.2, -0.2, 0.35}, {0.2, 0.2, 0.6}, 1500);

  const Result<ObjectSegment> segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kPlanar, SensorOnly(), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, normal), 2.0);
  EXPECT_GT(segment->plane->SignedDistance(kSensor_F), 0.0) << "normal faces the sensor";
  EXPECT_NEAR(segment->plane->SignedDistance(center), 0.0, 0.003);
  EXPECT_EQ(segment->method, SegmentationMethod::kPlanar);
  ASSERT_GT(segment->points.size(), 3000u);
  for (const Eigen::Vector3f& p : segment->points.points) {
    ASSERT_LT(std::abs(segment->plane->SignedDistance(p.cast<double>())), 0.0101);
  }
}

TEST(PlanarSegmenter, SameInputAndSeedGiveTheSameSegment) {
  NoisyPoints scene(8);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.3, 0.3,
                     0.005);
  scene.AddUniform({-0.15, -0.15, 0.05}, {0.15, 0.15, 0.3}, 800);
  const auto a = SegmentObject(scene.Cloud(), SegmentationMethod::kPlanar, SensorOnly(), {});
  const auto b = SegmentObject(scene.Cloud(), SegmentationMethod::kPlanar, SensorOnly(), {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->points.points, b->points.points);
  EXPECT_EQ(a->plane->normal, b->plane->normal);
}

TEST(PlanarSegmenter, TooFewPointsIsNoPlaneWithAReason) {
  NoisyPoints scene(9);
  scene.AddUniform({0, 0, 0}, {0.1, 0.1, 0.1}, 5);
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kPlanar, SensorOnly(), {});
  ASSERT_TRUE(segment.ok());
  EXPECT_TRUE(segment->points.empty());
  EXPECT_FALSE(segment->plane.has_value());
  EXPECT_NE(segment->reason.find("no plane"), std::string::npos) << segment->reason;
}

// The GPD tutorial's mug on a table: the table is the dominant plane, and its
// normal agrees with PCL's SACSegmentation run on the same voxel grid.
TEST(PlanarSegmenter, RealTableMatchesPclSacSegmentation) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud cloud = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  ASSERT_GT(cloud.size(), 100000u);
  SegmentationContext context;  // the tutorial cloud's sensor sits at the origin
  const auto segment = SegmentObject(cloud, SegmentationMethod::kPlanar, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;

  const testing::PclPlane oracle =
      testing::PclRansacPlane(testing::PclVoxel(testing::ToPcl(cloud.points), 0.004f), 0.01);
  EXPECT_LT(testing::AngleDeg(segment->plane->normal, oracle.normal), 2.0);
  const double oracle_inliers = static_cast<double>(oracle.inliers->indices.size());
  EXPECT_NEAR(static_cast<double>(segment->points.size()) / oracle_inliers, 1.0, 0.05);
}

}  // namespace
}  // namespace graspd
