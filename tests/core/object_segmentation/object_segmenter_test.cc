// SegmentObject: dispatch, method (8) none, validation and the shared
// preparation (finite points, voxel grid, colours, frame).
#include <gtest/gtest.h>

#include <limits>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::NoisyPoints;

constexpr SegmentationMethod kAll[] = {
    SegmentationMethod::kPlanar,           SegmentationMethod::kVerticalPlanarWithHandle,
    SegmentationMethod::kHorizontalPlanar, SegmentationMethod::kTabletop,
    SegmentationMethod::kCylinder,         SegmentationMethod::kSphere,
    SegmentationMethod::kRegionGrowing,    SegmentationMethod::kNone,
};

PointCloud ColouredPlaneWithHoles() {
  NoisyPoints scene(81);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.2, 0.2,
                     0.004);
  PointCloud cloud = scene.Cloud();
  cloud.colors.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cloud.colors[i] = Rgb{static_cast<std::uint8_t>(i % 251), 7, 9};
    if (i % 10 == 3) cloud.points[i].x() = std::numeric_limits<float>::quiet_NaN();
  }
  return cloud;
}

TEST(SegmentationMethodNames, RoundTripAndRejectUnknown) {
  for (const SegmentationMethod method : kAll) {
    EXPECT_EQ(ParseSegmentationMethod(SegmentationMethodName(method)), method);
  }
  EXPECT_STREQ(SegmentationMethodName(SegmentationMethod::kVerticalPlanarWithHandle),
               "vertical_planar_handle");
  EXPECT_FALSE(ParseSegmentationMethod("Cylinder").has_value());
  EXPECT_FALSE(ParseSegmentationMethod("").has_value());
}

TEST(ObjectSegmenter, NoneKeepsTheFinitePointsAsTheyAre) {
  const PointCloud cloud = ColouredPlaneWithHoles();
  const auto segment = SegmentObject(cloud, SegmentationMethod::kNone, {}, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_EQ(segment->method, SegmentationMethod::kNone);
  EXPECT_EQ(segment->input_points, cloud.CountFinite());
  ASSERT_EQ(segment->points.size(), cloud.CountFinite()) << "no voxel grid for none";
  std::size_t k = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!IsFinite(cloud.points[i])) continue;
    ASSERT_EQ(segment->points.points[k], cloud.points[i]);
    ASSERT_EQ(segment->points.colors[k], cloud.colors[i]);
    ++k;
  }
  EXPECT_EQ(segment->points.frame_id, "F");
  EXPECT_TRUE(segment->points.IsConsistent());
  EXPECT_TRUE(segment->reason.empty());
}

TEST(ObjectSegmenter, MethodsWorkOnVoxelCentroidsAndKeepColours) {
  const PointCloud cloud = ColouredPlaneWithHoles();
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  const auto segment = SegmentObject(cloud, SegmentationMethod::kPlanar, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_LT(segment->segmented_points, segment->input_points);
  EXPECT_EQ(segment->points.size(), segment->segmented_points);
  EXPECT_EQ(segment->points.colors.size(), segment->points.size());
  EXPECT_EQ(segment->points.frame_id, "F");
  EXPECT_GE(segment->ms, 0.0);
}

TEST(ObjectSegmenter, EmptyAndAllNaNCloudsAreEmptySegmentsForEveryMethod) {
  PointCloud nan_cloud = PointCloud::Unorganized(
      std::vector<Eigen::Vector3f>(5, Eigen::Vector3f::Constant(std::nanf(""))), "F");
  for (const PointCloud& cloud : {PointCloud{}, nan_cloud}) {
    for (const SegmentationMethod method : kAll) {
      const auto segment = SegmentObject(cloud, method, {}, {});
      ASSERT_TRUE(segment.ok()) << SegmentationMethodName(method);
      EXPECT_TRUE(segment->points.empty());
      EXPECT_EQ(segment->input_points, 0u);
      EXPECT_EQ(segment->method, method);
      EXPECT_FALSE(segment->reason.empty()) << SegmentationMethodName(method);
    }
  }
}

TEST(ObjectSegmenter, InconsistentCloudIsInvalidArgumentNamingTheField) {
  PointCloud cloud = PointCloud::Unorganized({Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones()});
  cloud.colors.resize(1);
  const auto segment = SegmentObject(cloud, SegmentationMethod::kPlanar, {}, {}, "objects[2]");
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(segment.error().field, "objects[2]");
}

TEST(ObjectSegmenter, UnknownMethodValueIsInvalidArgument) {
  const auto segment = SegmentObject(PointCloud{}, static_cast<SegmentationMethod>(42), {}, {});
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().field, "object.method");
}

TEST(ObjectSegmenter, BadConfigNamesTheKey) {
  const auto field_for = [](SegmentationConfig config) {
    const MaybeError e = ValidateSegmentationConfig(config);
    return e ? e->field : std::string("ok");
  };
  SegmentationConfig config;
  EXPECT_EQ(field_for(config), "ok");
  config.voxel_size_m = -0.001;
  EXPECT_EQ(field_for(config), "segmentation.voxel_size_m");
  config = {};
  config.min_radius_m = 0.3;
  EXPECT_EQ(field_for(config), "segmentation.min_radius_m");
  config = {};
  config.handle_min_distance_m = 0.2;
  EXPECT_EQ(field_for(config), "segmentation.handle_min_distance_m");
  config = {};
  config.plane_distance_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_for(config), "segmentation.plane_distance_m");
  config = {};
  config.ransac_iterations = 0;
  EXPECT_EQ(field_for(config), "segmentation.ransac_iterations");
  config = {};
  config.max_axis_tilt_deg = 90.0;
  EXPECT_EQ(field_for(config), "segmentation.max_axis_tilt_deg");
  config = {};
  config.normal_distance_weight = 1.5;
  EXPECT_EQ(field_for(config), "segmentation.normal_distance_weight");

  config = {};
  config.normal_radius_m = 0.0;
  const auto segment = SegmentObject(PointCloud{}, SegmentationMethod::kCylinder, {}, config);
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(segment.error().field, "segmentation.normal_radius_m");
}

TEST(ObjectSegmenter, BadContextNamesTheField) {
  SegmentationContext context;
  context.up_F = Eigen::Vector3d::Zero();
  auto segment = SegmentObject(PointCloud{}, SegmentationMethod::kTabletop, context, {});
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().field, "segmentation_context.up_F");

  context = {};
  context.support_plane_F = Plane{Eigen::Vector3d(0, 0, std::nan("")), 0.0};
  segment = SegmentObject(PointCloud{}, SegmentationMethod::kTabletop, context, {});
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().field, "segmentation_context.support_plane_F");

  context = {};
  context.sensor_origin_F.x() = std::numeric_limits<double>::infinity();
  segment = SegmentObject(PointCloud{}, SegmentationMethod::kNone, context, {});
  ASSERT_FALSE(segment.ok());
  EXPECT_EQ(segment.error().field, "segmentation_context.sensor_origin_F");
}

TEST(ObjectSegmenter, UnnormalisedUpAndSupportPlaneAreAccepted) {
  NoisyPoints scene(82);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.3, 0.3,
                     0.005);
  scene.AddBox({0, 0, 0}, 0.05, 0.05, 0.08, 0.003);
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = Eigen::Vector3d(0, 0, 3);
  context.support_plane_F = Plane{Eigen::Vector3d(0, 0, 2), 0.0};
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kTabletop, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_NEAR(segment->plane->normal.norm(), 1.0, 1e-12);
  for (const Eigen::Vector3f& p : segment->points.points) ASSERT_GT(p.z(), 0.01);
}

}  // namespace
}  // namespace graspd
