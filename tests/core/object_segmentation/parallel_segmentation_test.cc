// SegmentObjects: a frame's labelled clouds, each by its class's method, in
// parallel; input order, independent errors, thread-count-independent results.
#include "core/object_segmentation/parallel_segmentation.h"

#include <gtest/gtest.h>

#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

LabelledCloud Labelled(std::uint32_t id, const std::string& label, PointCloud cloud) {
  LabelledCloud object;
  object.id = id;
  object.detection.label = label;
  object.cloud = std::move(cloud);
  return object;
}

std::vector<LabelledCloud> Frame() {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  std::vector<LabelledCloud> objects;
  NoisyPoints cup(91);
  cup.AddRectangle({0, 0, 0}, x, y, 0.2, 0.2, 0.005);
  cup.AddCylinderSide({0, 0, 0}, 0.04, 0.1, 0.003, kSensor_F);
  objects.push_back(Labelled(1, "cup", cup.Cloud()));
  NoisyPoints orange(92);
  orange.AddSphereCap({0.3, 0, 0.04}, 0.04, 0.003, kSensor_F);
  objects.push_back(Labelled(2, "orange", orange.Cloud()));
  PointCloud broken = PointCloud::Unorganized({Eigen::Vector3f::Zero()});
  broken.width = 7;
  objects.push_back(Labelled(3, "dog", broken));
  NoisyPoints book(93);
  book.AddRectangle({-0.3, 0, 0.02}, x, y, 0.15, 0.22, 0.003);
  objects.push_back(Labelled(4, "book", book.Cloud()));
  objects.push_back(Labelled(5, "person", PointCloud{}));
  NoisyPoints fridge(94);
  fridge.AddRectangle({0, 0.3, 0.55}, x, z, 0.5, 0.7, 0.005);
  fridge.AddRectangle({0.15, 0.24, 0.55}, x, z, 0.02, 0.2, 0.003);
  objects.push_back(Labelled(6, "refrigerator", fridge.Cloud()));
  return objects;
}

SegmentationContext TableContext() {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  context.support_plane_F = Plane{kUp_F, 0.0};
  return context;
}

TEST(SegmentObjects, ResultsInInputOrderWithTheClassMethodAndIndependentErrors) {
  const std::vector<LabelledCloud> objects = Frame();
  const auto results =
      SegmentObjects(objects, ClassMethodTable::BuiltIn(), TableContext(), {}, /*threads=*/2);
  ASSERT_EQ(results.size(), objects.size());
  ASSERT_FALSE(results[2].ok());
  EXPECT_EQ(results[2].error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(results[2].error().field, "objects[2]");
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (i == 2) continue;
    ASSERT_TRUE(results[i].ok()) << i << ": " << results[i].error().ToString();
    EXPECT_EQ(results[i]->method,
              ClassMethodTable::BuiltIn().MethodFor(objects[i].detection.label));
  }
  ASSERT_TRUE(results[0]->cylinder.has_value()) << results[0]->reason;
  EXPECT_NEAR(results[0]->cylinder->radius_m, 0.04, 0.002);
  ASSERT_TRUE(results[1]->sphere.has_value()) << results[1]->reason;
  EXPECT_NEAR(results[1]->sphere->radius_m, 0.04, 0.002);
  EXPECT_TRUE(results[3]->plane.has_value()) << results[3]->reason;
  EXPECT_TRUE(results[4]->points.empty());
  EXPECT_FALSE(results[4]->reason.empty());
  EXPECT_GT(results[5]->handle.size(), 30u) << results[5]->reason;
}

void ExpectSameSegments(const std::vector<Result<ObjectSegment>>& a,
                        const std::vector<Result<ObjectSegment>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].ok(), b[i].ok()) << i;
    if (!a[i].ok()) {
      EXPECT_EQ(a[i].error().ToString(), b[i].error().ToString());
      continue;
    }
    EXPECT_EQ(a[i]->points.points, b[i]->points.points) << i;
    EXPECT_EQ(a[i]->handle.points, b[i]->handle.points) << i;
    EXPECT_EQ(a[i]->reason, b[i]->reason) << i;
    EXPECT_EQ(a[i]->cylinder.has_value(), b[i]->cylinder.has_value()) << i;
    EXPECT_EQ(a[i]->sphere.has_value(), b[i]->sphere.has_value()) << i;
    EXPECT_EQ(a[i]->plane.has_value(), b[i]->plane.has_value()) << i;
    if (a[i]->cylinder && b[i]->cylinder) {
      EXPECT_EQ(a[i]->cylinder->radius_m, b[i]->cylinder->radius_m);
    }
    if (a[i]->sphere && b[i]->sphere) {
      EXPECT_EQ(a[i]->sphere->center_F, b[i]->sphere->center_F);
    }
    if (a[i]->plane && b[i]->plane) {
      EXPECT_EQ(a[i]->plane->normal, b[i]->plane->normal);
    }
  }
}

TEST(SegmentObjects, OneTwoAndManyThreadsGiveTheSameSegments) {
  const std::vector<LabelledCloud> objects = Frame();
  const ClassMethodTable& table = ClassMethodTable::BuiltIn();
  const auto serial = SegmentObjects(objects, table, TableContext(), {}, 1);
  // The reference itself is a real segmentation, not six errors alike: every
  // object but the broken cloud (2) segments, the four with points into
  // non-empty segments with their shape, the empty "person" (4) into nothing.
  ASSERT_EQ(serial.size(), objects.size());
  std::size_t segmented = 0;
  for (std::size_t i = 0; i < serial.size(); ++i) {
    if (i == 2) {
      EXPECT_FALSE(serial[i].ok());
      continue;
    }
    ASSERT_TRUE(serial[i].ok()) << i << ": " << serial[i].error().ToString();
    if (i == 4) {
      EXPECT_TRUE(serial[i]->points.empty());
      continue;
    }
    EXPECT_FALSE(serial[i]->points.empty()) << i << ": " << serial[i]->reason;
    if (!serial[i]->points.empty()) ++segmented;
  }
  EXPECT_EQ(segmented, 4u);
  EXPECT_TRUE(serial[0]->cylinder.has_value()) << serial[0]->reason;
  EXPECT_TRUE(serial[1]->sphere.has_value()) << serial[1]->reason;
  EXPECT_TRUE(serial[3]->plane.has_value()) << serial[3]->reason;
  EXPECT_GT(serial[5]->handle.size(), 30u) << serial[5]->reason;
  ExpectSameSegments(serial, SegmentObjects(objects, table, TableContext(), {}, 2));
  ExpectSameSegments(serial, SegmentObjects(objects, table, TableContext(), {}, 16));
  ExpectSameSegments(serial, SegmentObjects(objects, table, TableContext(), {}, 0));
}

TEST(SegmentObjects, NoObjectsIsNoResults) {
  EXPECT_TRUE(SegmentObjects({}, ClassMethodTable::BuiltIn(), {}, {}, 2).empty());
}

TEST(SegmentObjects, ABadConfigFailsEveryObjectAlike) {
  SegmentationConfig config;
  config.ransac_iterations = 0;
  const auto results =
      SegmentObjects(Frame(), ClassMethodTable::BuiltIn(), TableContext(), config, 2);
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_FALSE(results[i].ok());
    if (i != 2) {
      EXPECT_EQ(results[i].error().field, "segmentation.ransac_iterations");
    }
  }
}

}  // namespace
}  // namespace graspd
