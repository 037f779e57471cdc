// DetectionPlanner (pipeline B in core) on the real TUM desk frame with the
// shared Yolo-Fastest XL detector: every detected object is segmented by its
// class's method, the same answer with 1 and 2 segmentation threads, and the
// target's grasps stand on its own support.
#include "core/detection_planning/detection_planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::DataPath;

class DetectionPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = DataPath("detector/yolo-fastest-1.1");
    GRASPD_REQUIRE_DATA(dir / "yolo-fastest-1.1-xl.weights");
    GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_depth.png"));
    DetectorConfig config;
    config.model_path = (dir / "yolo-fastest-1.1-xl.weights").string();
    config.config_path = (dir / "yolo-fastest-1.1-xl.cfg").string();
    config.names_path = (dir / "coco.names").string();
    Result<std::unique_ptr<ObjectDetector>> detector = ObjectDetector::Load(config);
    ASSERT_TRUE(detector.ok()) << detector.error().ToString();
    detector_ = std::move(detector).value();
    depth_ = testing::ReadFileBytes(DataPath("rgbd/open3d/TUM_depth.png"));
    color_ = testing::ReadFileBytes(DataPath("rgbd/open3d/TUM_color.png"));
    ImageView depth{0, 0, ImageEncoding::kPng, depth_, 1.0 / 5000.0};
    ImageView color{0, 0, ImageEncoding::kPng, color_, 0.0};
    Result<RgbdImages> images =
        DecodeRgbd(depth, &color, PinholeIntrinsics{640, 480, 525, 525, 319.5, 239.5});
    ASSERT_TRUE(images.ok()) << images.error().ToString();
    images_ = std::move(images).value();
  }
  Result<DetectionPlanResult> Plan(const DetectionPlanRequest& request, int threads) {
    DetectionPlannerConfig config;
    config.threads = threads;
    return DetectionPlanner(*detector_, ClassMethodTable::BuiltIn(), config).Plan(images_, request);
  }
  std::unique_ptr<ObjectDetector> detector_;
  std::string depth_, color_;
  RgbdImages images_;
};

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
