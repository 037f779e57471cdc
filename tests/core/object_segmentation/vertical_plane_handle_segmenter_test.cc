// Method (2), vertical planar with handle: a door or fridge front and the
// handle in front of it.
#include <gtest/gtest.h>

#include "core/object_segmentation/object_segmenter.h"
#include "tests/core/object_segmentation/primitive_clouds.h"

namespace graspd {
namespace {

using testing::AngleBetweenDeg;
using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(),
                      kZ = Eigen::Vector3d::UnitZ();

// A fridge door in the plane y = 0.3 (facing the sensor at -y), a bar handle
// 20 cm tall 5 cm in front of it, a bag 20 cm in front (too far to be a
// handle) and a shelf behind the door (the wrong side).
void AddDoor(NoisyPoints& scene) { scene.AddRectangle({0, 0.3, 0.55}, kX, kZ, 0.5, 0.7, 0.005); }
void AddHandle(NoisyPoints& scene) {
  scene.AddRectangle({0.15, 0.24, 0.55}, kX, kZ, 0.02, 0.2, 0.003);  // front face
  scene.AddRectangle({0.14, 0.25, 0.55}, kY, kZ, 0.02, 0.2, 0.003);  // sides
  scene.AddRectangle({0.16, 0.25, 0.55}, kY, kZ, 0.02, 0.2, 0.003);
}
void AddDistractors(NoisyPoints& scene) {
  scene.AddSphereCap({-0.1, 0.1, 0.5}, 0.04, 0.004, kSensor_F);
  scene.AddRectangle({-0.1, 0.4, 0.3}, kX, kY, 0.2, 0.1, 0.005);
}

bool InHandle(const Eigen::Vector3f& p) {
  return p.x() > 0.13 && p.x() < 0.17 && p.y() > 0.23 && p.y() < 0.27 && p.z() > 0.44 &&
         p.z() < 0.66;
}

SegmentationContext Context(bool with_up) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  if (with_up) context.up_F = kUp_F;
  return context;
}

class VerticalPlaneHandleSegmenter : public ::testing::TestWithParam<bool> {};

TEST_P(VerticalPlaneHandleSegmenter, DoorYieldsItsHandleAndNotThePlane) {
  NoisyPoints scene(51);
  AddDoor(scene);
  AddHandle(scene);
  AddDistractors(scene);
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kVerticalPlanarWithHandle,
                                     Context(GetParam()), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, -kY), 2.0);
  EXPECT_NEAR(segment->plane->SignedDistance({0, 0.3, 0}), 0.0, 0.003);

  ASSERT_GT(segment->handle.size(), 60u) << segment->reason;
  for (const Eigen::Vector3f& p : segment->handle.points) {
    ASSERT_TRUE(InHandle(p)) << p.transpose();
    ASSERT_GT(segment->plane->SignedDistance(p.cast<double>()), 0.01) << "a plane point";
  }
  // The object is the door with its handle, without the bag or the shelf.
  std::size_t handle_in_object = 0;
  for (const Eigen::Vector3f& p : segment->points.points) {
    ASSERT_LT(std::abs(p.y() - 0.3), 0.08) << p.transpose();
    handle_in_object += InHandle(p) ? 1 : 0;
  }
  EXPECT_EQ(handle_in_object, segment->handle.size());
  EXPECT_GT(segment->points.size(), 5000u);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutUp, VerticalPlaneHandleSegmenter, ::testing::Bool());

TEST(VerticalPlaneHandleSegmenterUp, PrefersTheDoorToALargerFloor) {
  NoisyPoints scene(52);
  AddDoor(scene);
  AddHandle(scene);
  scene.AddRectangle({0, 0, 0}, kX, kY, 0.8, 0.55, 0.005);  // floor in front of the door
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kVerticalPlanarWithHandle,
                                     Context(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  ASSERT_TRUE(segment->plane.has_value()) << segment->reason;
  EXPECT_LT(AngleBetweenDeg(segment->plane->normal, -kY), 2.0);
  ASSERT_GT(segment->handle.size(), 60u) << segment->reason;
  for (const Eigen::Vector3f& p : segment->handle.points) ASSERT_TRUE(InHandle(p));
}

TEST(VerticalPlaneHandleSegmenterUp, PlainDoorHasNoHandleButKeepsThePlane) {
  NoisyPoints scene(53);
  AddDoor(scene);
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kVerticalPlanarWithHandle,
                                     Context(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_TRUE(segment->handle.empty());
  EXPECT_NE(segment->reason.find("no handle"), std::string::npos) << segment->reason;
  EXPECT_GT(segment->points.size(), 5000u);
}

TEST(VerticalPlaneHandleSegmenterUp, OnlyAFloorIsNoVerticalPlane) {
  NoisyPoints scene(54);
  scene.AddRectangle({0, 0, 0}, kX, kY, 0.5, 0.5, 0.005);
  const auto segment = SegmentObject(scene.Cloud(), SegmentationMethod::kVerticalPlanarWithHandle,
                                     Context(true), {});
  ASSERT_TRUE(segment.ok()) << segment.error().ToString();
  EXPECT_TRUE(segment->points.empty());
  EXPECT_NE(segment->reason.find("no vertical plane"), std::string::npos) << segment->reason;
}

}  // namespace
}  // namespace graspd
