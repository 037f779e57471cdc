// DetectionPlanner (pipeline B in core) on the real TUM desk frame with the
// shared Yolo-Fastest XL detector: every detected object is segmented by its
// class's method, the same answer with 1 and 2 segmentation threads, and the
// target's grasps stand on its own support.
#include "core/pipelines/detection/detection_pipeline.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/core/pipelines/detection/tum_desk_fixture.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using DetectionPlannerTest = TumDeskTest;

TEST_F(DetectionPlannerTest, EveryObjectGetsItsClassMethodAndThreadsDoNotChangeTheAnswer) {
  DetectionPlanRequest request;
  request.max_grasps = 64;
  Result<DetectionPlanResult> one = Plan(request, 1);
  Result<DetectionPlanResult> two = Plan(request, 2);
  ASSERT_TRUE(one.ok()) << one.error().ToString();
  ASSERT_TRUE(two.ok());
  ASSERT_GE(one->plan.objects.size(), 4u);
  ASSERT_EQ(one->plan.objects.size(), two->plan.objects.size());
  for (std::size_t i = 0; i < one->plan.objects.size(); ++i) {
    const DetectedObject& a = one->plan.objects[i];
    const DetectedObject& b = two->plan.objects[i];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.point_count, b.point_count) << a.label;
    EXPECT_EQ(a.segmentation, b.segmentation);
    if (!a.segmentation.empty()) {
      EXPECT_EQ(a.segmentation,
                SegmentationMethodName(ClassMethodTable::BuiltIn().MethodFor(a.label)))
          << a.label;
    }
  }
  EXPECT_EQ(one->plan.grasps.size(), two->plan.grasps.size());
}

TEST_F(DetectionPlannerTest, TheBottleIsGraspedAboveItsOwnSupport) {
  DetectionPlanRequest request;
  request.target_class = "bottle";
  Result<DetectionPlanResult> result = Plan(request, 2);
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  ASSERT_EQ(result->plan.objects.size(), 1u);
  ASSERT_TRUE(result->plan.support_plane);
  const Plane& table = *result->plan.support_plane;
  ASSERT_FALSE(result->plan.grasps.empty()) << result->plan.reason;
  const OrientedBox& box = result->plan.objects[0].collision_box;
  // A standing bottle: its box's long side is the table normal, 10-40 cm tall.
  EXPECT_GT(std::abs(box.X_FB.linear().col(2).dot(table.normal)), 0.99);
  EXPECT_GT(box.size_m.z(), 0.10);
  EXPECT_LT(box.size_m.z(), 0.40);
  EXPECT_LT(box.size_m.head<2>().maxCoeff(), 0.11);  // fits the default 11 cm gripper
  for (const Grasp& g : result->plan.grasps) {
    ASSERT_TRUE(g.image_grasp);
    const ImageBox& b = result->plan.objects[0].image_box.value();
    EXPECT_TRUE(b.Contains(static_cast<int>(g.image_grasp->center_u_px),
                           static_cast<int>(g.image_grasp->center_v_px)));
    EXPECT_GT(table.SignedDistance(g.X_FG.translation()), 0.0);
  }
}

TEST_F(DetectionPlannerTest, ClearErrorsForMissingColourEmptyDepthAndUnknownClass) {
  DetectionPlanRequest request;
  request.target_class = "unicorn";
  Result<DetectionPlanResult> unknown = Plan(request, 1);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().field, "target.class_name");
  request.target_class.clear();
  images_.color.reset();
  Result<DetectionPlanResult> no_color = Plan(request, 1);
  ASSERT_FALSE(no_color.ok());
  EXPECT_EQ(no_color.error().field, "rgbd.color");
  SetUp();  // colour back
  for (float& z : images_.depth.depth_m) z = std::nanf("");
  Result<DetectionPlanResult> no_depth = Plan(request, 1);
  ASSERT_FALSE(no_depth.ok());
  EXPECT_EQ(no_depth.error().field, "rgbd.depth");
}

}  // namespace
}  // namespace graspd
