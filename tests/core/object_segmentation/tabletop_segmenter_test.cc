// Method (4), tabletop: the points between the sensor and the support plane.
#include <gtest/gtest.h>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::AngleBetweenDeg;
using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

// A 50 x 50 cm table (z = 0) and an 8 x 6 x 12 cm box standing on it.
PointCloud BoxOnTable() {
  NoisyPoints scene(61);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.5, 0.5,
                     0.005);
  scene.AddBox({0.05, 0.02, 0}, 0.08, 0.06, 0.12, 0.003);
  return scene.Cloud();
}

bool InBox(const Eigen::Vector3f& p) {
  return p.x() > 0.0 && p.x() < 0.1 && p.y() > -0.02 && p.y() < 0.06 && p.z() < 0.13;
}

void ExpectTheBoxOnly(const ObjectSegment& segment) {
  ASSERT_GT(segment.points.size(), 800u) << segment.reason;
  double top = 0.0;
  for (const Eigen::Vector3f& p : segment.points.points) {
    ASSERT_TRUE(InBox(p)) << p.transpose();
    ASSERT_GT(p.z(), 0.005) << "a table point";
    top = std::max(top, static_cast<double>(p.z()));
  }
  EXPECT_GT(top, 0.115) << "the box's top is kept";
}

TEST(TabletopSegmenter, KeepsTheObjectAboveAGivenSupportPlane) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.support_plane_F = Plane{-kUp_F, 0.0};  // either orientation: it faces the sensor after
  const auto segment = SegmentObject(BoxOnTable(), SegmentationMethod::kTabletop, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectTheBoxOnly(*segment);
  ASSERT_TRUE(segment->plane.has_value());
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, kUp_F), 1e-9);
}

TEST(TabletopSegmenter, FitsTheHorizontalSupportWithUp) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  const auto segment = SegmentObject(BoxOnTable(), SegmentationMethod::kTabletop, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectTheBoxOnly(*segment);
  ASSERT_TRUE(segment->plane.has_value());
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, kUp_F), 2.0);
  EXPECT_NEAR(segment->plane->d, 0.0, 0.003);
}

TEST(TabletopSegmenter, FitsTheDominantPlaneWithoutUpOrSupport) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  const auto segment = SegmentObject(BoxOnTable(), SegmentationMethod::kTabletop, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectTheBoxOnly(*segment);
}

TEST(TabletopSegmenter, NothingAboveTheTableIsEmptyWithAReason) {
  NoisyPoints scene(62);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.3, 0.3,
                     0.005);
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.support_plane_F = Plane{kUp_F, 0.0};
  SegmentationConfig config;
  config.support_clearance_m = 0.01;  // five noise sigmas
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kTabletop, context, config);
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_TRUE(segment->points.empty());
  EXPECT_FALSE(segment->reason.empty());
}

}  // namespace
}  // namespace graspd
