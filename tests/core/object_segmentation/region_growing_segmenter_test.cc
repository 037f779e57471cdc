// Method (7), region growing: the largest smooth region.
#include <gtest/gtest.h>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

const Eigen::Vector3d kBig(0.0, 0.0, 0.07), kSmall(0.3, 0.0, 0.04);

// Two separated blobs: a 7 cm ball (the dog) and a 4 cm ball (its toy).
void AddBlobs(NoisyPoints& scene) {
  scene.AddSphereCap(kBig, 0.07, 0.003, kSensor_F);
  scene.AddSphereCap(kSmall, 0.04, 0.003, kSensor_F);
}

std::size_t CountNear(const PointCloud& cloud, const Eigen::Vector3d& center, double radius) {
  std::size_t n = 0;
  for (const Eigen::Vector3f& p : cloud.points) n += (p.cast<double>() - center).norm() < radius;
  return n;
}

SegmentationConfig NoVoxelGrid() {
  SegmentationConfig config;
  config.voxel_size_m = 0.0;  // the input points are the method's points
  return config;
}

TEST(RegionGrowingSegmenter, KeepsTheLargerOfTwoSeparatedBlobs) {
  NoisyPoints scene(71);
  AddBlobs(scene);
  const PointCloud cloud = scene.Cloud();
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  const auto segment =
      SegmentObject(cloud, SegmentationMethod::kRegionGrowing, context, NoVoxelGrid());
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_FALSE(segment->points.empty()) << segment->reason;
  EXPECT_EQ(CountNear(segment->points, kBig, 0.085), segment->points.size()) << "big ball only";
  EXPECT_GT(static_cast<double>(segment->points.size()),
            0.9 * static_cast<double>(CountNear(cloud, kBig, 0.085)))
      << "the whole ball, not a fragment";
}

TEST(RegionGrowingSegmenter, TheTableIsNoRegionWhenTheSupportPlaneIsKnown) {
  NoisyPoints scene(72);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.5, 0.5,
                     0.004);
  scene.AddSphereCap(kBig, 0.07, 0.004, kSensor_F);
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  context.support_plane_F = Plane{kUp_F, 0.0};
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kRegionGrowing, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_FALSE(segment->points.empty()) << segment->reason;
  EXPECT_EQ(CountNear(segment->points, kBig, 0.085), segment->points.size());

  // Without the drop the table is the largest smooth region.
  SegmentationConfig keep_table;
  keep_table.drop_support_points = false;
  const auto with_table =
      SegmentObject(scene.Cloud(), SegmentationMethod::kRegionGrowing, context, keep_table);
  ASSERT_TRUE(with_table.ok());
  EXPECT_LT(CountNear(with_table->points, kBig, 0.085), with_table->points.size() / 2);
}

TEST(RegionGrowingSegmenter, TooFewPointsIsNoRegionWithAReason) {
  NoisyPoints scene(73);
  scene.AddUniform({0, 0, 0}, {0.05, 0.05, 0.05}, 10);
  SegmentationContext context;
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kRegionGrowing, context, {});
  ASSERT_TRUE(segment.ok());
  EXPECT_TRUE(segment->points.empty());
  EXPECT_NE(segment->reason.find("no region"), std::string::npos) << segment->reason;
}

// Regression (fuzz/object_model_fuzzer): points too far apart for any normal
// (no neighbour within normal_radius_m) made PCL's RegionGrowing read an
// empty seed list and crash.
TEST(RegionGrowingSegmenter, PointsWithoutNormalsAreNoRegionNotACrash) {
  NoisyPoints scene(74);
  for (int i = 0; i < 60; ++i) scene.Add({0.1 * (i % 8), 0.1 * (i / 8), 0.5});
  SegmentationContext context;
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kRegionGrowing, context, NoVoxelGrid());
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_TRUE(segment->points.empty());
  EXPECT_NE(segment->reason.find("with a surface normal"), std::string::npos) << segment->reason;
}

}  // namespace
}  // namespace graspd
