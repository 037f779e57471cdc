// Method (5), cylinder: PCL's SACMODEL_CYLINDER from normals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::kUp_F;
using testing::LineAngleDeg;
using testing::NoisyPoints;

SegmentationContext TableContext(bool with_support) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  if (with_support) context.support_plane_F = Plane{kUp_F, 0.0};
  return context;
}

// Distance of p from the model's axis.
double AxisDistance(const CylinderModel& model, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - model.point_on_axis_F;
  return (d - model.axis_F * model.axis_F.dot(d)).norm();
}

void ExpectMug(const ObjectSegment& segment, double radius) {
  ASSERT_TRUE(segment.cylinder.has_value()) << segment.reason;
  const CylinderModel& model = *segment.cylinder;
  EXPECT_NEAR(model.radius_m, radius, 0.05 * radius);
  EXPECT_LT(LineAngleDeg(model.axis_F, kUp_F), 3.0);
  EXPECT_LT(Eigen::Vector2d(model.point_on_axis_F.x(), model.point_on_axis_F.y()).norm(), 0.004);
  ASSERT_GT(segment.points.size(), 200u);
  for (const Eigen::Vector3f& p : segment.points.points) {
    ASSERT_NEAR(AxisDistance(model, p.cast<double>()), model.radius_m, 0.0101);
    ASSERT_GT(p.z(), 0.005) << "a table point";
  }
}

TEST(CylinderSegmenter, MugOnATableHasItsRadiusWithin5Percent) {
  NoisyPoints scene(21);
  scene.AddRectangle({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.25, 0.25,
                     0.005);
  scene.AddCylinderSide({0, 0, 0}, 0.04, 0.10, 0.003, kSensor_F);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kCylinder, TableContext(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectMug(*segment, 0.04);
  EXPECT_LT(segment->segmented_points, segment->input_points) << "table points dropped first";
}

TEST(CylinderSegmenter, CylinderAloneNeedsNoSupportPlane) {
  NoisyPoints scene(22);
  scene.AddCylinderSide({0, 0, 0.01}, 0.03, 0.15, 0.003, kSensor_F);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kCylinder, TableContext(false), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ExpectMug(*segment, 0.03);
}

TEST(CylinderSegmenter, TooFewPointsIsNoCylinderWithAReason) {
  NoisyPoints scene(23);
  scene.AddUniform({0, 0, 0.1}, {0.05, 0.05, 0.15}, 8);
  const auto segment =
      SegmentObject(scene.Cloud(), SegmentationMethod::kCylinder, TableContext(false), {});
  ASSERT_TRUE(segment.ok());
  EXPECT_TRUE(segment->points.empty());
  EXPECT_FALSE(segment->cylinder.has_value());
  EXPECT_NE(segment->reason.find("no cylinder"), std::string::npos) << segment->reason;
}

// The GPD tutorial's spray can: a merged all-round cloud whose axis is the
// cloud's z axis. Reference radius: the median distance from that axis of
// the middle band (|z| < 3 cm, clear of the caps), 2.73 cm.
TEST(CylinderSegmenter, RealSprayCanMatchesItsMeasuredRadius) {
  const auto path = testing::DataPath("clouds/gpd/krylon.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud cloud = testing::LoadDataCloud("clouds/gpd/krylon.pcd");
  std::vector<double> band;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (IsFinite(p) && std::abs(p.z()) < 0.03) band.push_back(std::hypot(p.x(), p.y()));
  }
  ASSERT_GT(band.size(), 1000u);
  std::nth_element(band.begin(), band.begin() + band.size() / 2, band.end());
  const double reference = band[band.size() / 2];

  SegmentationContext context;
  const auto segment = SegmentObject(cloud, SegmentationMethod::kCylinder, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->cylinder.has_value()) << segment->reason;
  EXPECT_NEAR(segment->cylinder->radius_m, reference, 0.05 * reference);
  EXPECT_LT(LineAngleDeg(segment->cylinder->axis_F, Eigen::Vector3d::UnitZ()), 3.0);
  EXPECT_GT(segment->points.size(), segment->segmented_points / 3);
}

// The GPD tutorial's mug, cut out of the scene with PCL (the textbook plane
// removal + Euclidean clusters): the cylinder stands on the table (axis along
// the table normal) and its radius is the mug's, about 4 cm (the handle-free
// half of the mug's silhouette is 3.8–4.0 cm wide at mid height).
TEST(CylinderSegmenter, RealMugStandsOnTheTable) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud cloud = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  const auto pcl_cloud = testing::PclVoxel(testing::ToPcl(cloud.points), 0.003f);
  const testing::PclPlane table = testing::PclRansacPlane(pcl_cloud, 0.01);
  std::vector<bool> is_table(pcl_cloud->size(), false);
  for (const int i : table.inliers->indices) is_table[static_cast<std::size_t>(i)] = true;
  std::vector<Eigen::Vector3f> rest;
  for (std::size_t i = 0; i < pcl_cloud->size(); ++i) {
    if (!is_table[i]) rest.push_back((*pcl_cloud)[i].getVector3fMap());
  }
  const auto clusters = testing::PclClusters(testing::ToPcl(rest), 0.02, 100);
  ASSERT_FALSE(clusters.empty());
  std::vector<Eigen::Vector3f> mug;
  for (const int i : clusters.front().indices) mug.push_back(rest[static_cast<std::size_t>(i)]);

  SegmentationContext context;  // the sensor at the origin
  const auto segment =
      SegmentObject(PointCloud::Unorganized(mug), SegmentationMethod::kCylinder, context, {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->cylinder.has_value()) << segment->reason;
  EXPECT_GT(segment->cylinder->radius_m, 0.035);
  EXPECT_LT(segment->cylinder->radius_m, 0.045);
  EXPECT_LT(LineAngleDeg(segment->cylinder->axis_F, table.normal), 5.0);
  EXPECT_GT(segment->points.size(), 200u);
}

}  // namespace
}  // namespace graspd
