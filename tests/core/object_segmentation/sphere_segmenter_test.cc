// Method (6), sphere: PCL's SACMODEL_SPHERE within the radius bounds.
#include <gtest/gtest.h>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

SegmentationContext TableContext(bool with_support) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  if (with_support) context.support_plane_F = Plane{kUp_F, 0.0};
  return context;
}

void ExpectBall(const ObjectSegment& segment, const Eigen::Vector3d& center, double radius) {
  ASSERT_TRUE(segment.sphere.has_value()) << segment.reason;
  EXPECT_NEAR(segment.sphere->radius_m, radius, 0.05 * radius);
  EXPECT_LT((segment.sphere->center_F - center).norm(), 0.005);
  ASSERT_GT(segment.points.size(), 100u);
  for (const Eigen::Vector3f& p : segment.points.points) {
    ASSERT_NEAR((p.cast<double>() - segment.sphere->center_F).norm(), segment.sphere->radius_m,
                0.0101);
  }
}

TEST(SphereSegmenter, OrangeOnATableHasItsRadiusWithin5Percent) {
  const Eigen::Vector3d center(0.02, -0.01, 0.035);
  NoisyPoints scene(31);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.2, 0.2,
                     0.005);
  scene.AddSphereCap(center, 0.035, 0.003, kSensor_F);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kSphere, TableContext(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectBall(*segment, center, 0.035);
  for (const Eigen::Vector3f& p : segment->points.points) ASSERT_GT(p.z(), 0.01) << "table point";
}

TEST(SphereSegmenter, BallWithClutterNeedsNoSupportPlane) {
  const Eigen::Vector3d center(0.0, 0.0, 0.11);
  NoisyPoints scene(32);
  scene.AddSphereCap(center, 0.11, 0.006, kSensor_F);  // a football
  scene.AddUniform({-0.15, -0.15, 0.0}, {0.15, 0.15, 0.25}, 300);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kSphere, TableContext(false), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectBall(*segment, center, 0.11);
}

TEST(SphereSegmenter, RadiusBoundsExcludeABallTooBig) {
  NoisyPoints scene(33, 0.0005);
  scene.AddSphereCap({0, 0, 0.2}, 0.2, 0.006, kSensor_F);
  SegmentationConfig config;
  config.max_radius_m = 0.05;
  config.sphere_distance_m = 0.002;
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kSphere, TableContext(false), config);
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  if (segment->sphere) {
    EXPECT_LE(segment->sphere->radius_m, 0.05);
    EXPECT_LT(segment->points.size(), segment->segmented_points / 4);
  } else {
    EXPECT_NE(segment->reason.find("no sphere"), std::string::npos) << segment->reason;
  }
}

}  // namespace
}  // namespace graspd
