// The analytic planner on a synthetic box and on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/generative/depth_grasp_planner.h"
#include "core/generative/rectangle_metric.h"

namespace graspd {
namespace {

// A 640x480 view of a table at 0.8 m with a 90x30 px block 4 cm high whose
// long side runs along image x.
struct BlockScene {
  DepthImage depth;
  PinholeIntrinsics k{640, 480, 525, 525, 319.5, 239.5};
  BlockScene() {
    depth.width_px = 640;
    depth.height_px = 480;
    depth.depth_m.assign(640 * 480, 0.8f);
    for (int v = 225; v < 255; ++v) {
      for (int u = 275; u < 365; ++u) depth.depth_m[v * 640 + u] = 0.76f;
    }
  }
  DepthPlanRequest Request() const {
    DepthPlanRequest r;
    r.depth = &depth;
    r.intrinsics = k;
    return r;
  }
};

TEST(AnalyticDepthPlannerTest, GraspsABlockAcrossItsNarrowSide) {
  BlockScene scene;
  auto planner = MakeAnalyticDepthPlanner();
  EXPECT_EQ(planner->name(), "analytic_depth");
  auto res = planner->Plan(scene.Request());
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  ASSERT_FALSE(res->grasps_C.empty()) << res->reason;
  const ImageGrasp& g = *res->grasps_C.front().image_grasp;
  EXPECT_NEAR(g.center_u_px, 320, 30);
  EXPECT_NEAR(g.center_v_px, 240, 4);
  // Closing along image y (the 30 px side), a little wider than the block.
  EXPECT_LT(AngleDifferenceModPi(g.angle_rad, std::numbers::pi / 2), 0.2);
  EXPECT_GT(g.width_px, 30);
  EXPECT_LT(g.width_px, 50);
  const Grasp& grasp = res->grasps_C.front();
  EXPECT_NEAR(grasp.X_FG.translation().z(), 0.76, 0.01);
  EXPECT_NEAR(std::abs(grasp.X_FG.linear().col(0).y()), 1.0, 0.05);
  EXPECT_EQ(grasp.planner, "analytic_depth");
}

TEST(AnalyticDepthPlannerTest, TargetBoxPicksItsObject) {
  BlockScene scene;
  // A second, smaller block far from the first: the box aims at it.
  for (int v = 90; v < 110; ++v) {
    for (int u = 80; u < 140; ++u) scene.depth.depth_m[v * 640 + u] = 0.77f;
  }
  DepthPlanRequest r = scene.Request();
  r.target_box = ImageBox{60, 70, 100, 60};
  r.max_grasps = 4;
  auto res = MakeAnalyticDepthPlanner()->Plan(r);
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  ASSERT_FALSE(res->grasps_C.empty()) << res->reason;
  for (const Grasp& g : res->grasps_C) {
    EXPECT_TRUE(r.target_box->Contains(static_cast<int>(g.image_grasp->center_u_px),
                                       static_cast<int>(g.image_grasp->center_v_px)));
  }
  EXPECT_NEAR(res->grasps_C.front().image_grasp->center_v_px, 100, 4);
}

TEST(AnalyticDepthPlannerTest, NarrowGripperDropsTheGrasp) {
  BlockScene scene;
  DepthPlanRequest r = scene.Request();
  r.gripper.max_opening_m = 0.02;  // the block is 30 px ≈ 4.3 cm across
  r.gripper.min_opening_m = 0.0;
  auto res = MakeAnalyticDepthPlanner()->Plan(r);
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  EXPECT_TRUE(res->grasps_C.empty());
  EXPECT_FALSE(res->reason.empty());
}

TEST(AnalyticDepthPlannerTest, HolesAreInpaintedAndAFlatTableHasNoGrasp) {
  BlockScene scene;
  std::fill(scene.depth.depth_m.begin(), scene.depth.depth_m.end(), 0.8f);
  for (int i = 0; i < 640 * 480; i += 7) scene.depth.depth_m[i] = std::nanf("");
  auto res = MakeAnalyticDepthPlanner()->Plan(scene.Request());
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  EXPECT_TRUE(res->grasps_C.empty());
}

TEST(AnalyticDepthPlannerTest, ImplausibleDepthIsInvalidArgument) {
  BlockScene scene;
  for (float& z : scene.depth.depth_m) z *= 1000.0f;  // millimetres as metres
  auto res = MakeAnalyticDepthPlanner()->Plan(scene.Request());
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(res.error().field, "rgbd.depth");
  const BlockScene fresh;  // Request() points into it: it must outlive the call
  DepthPlanRequest r = fresh.Request();
  r.gripper.max_opening_m = -1;
  auto bad_gripper = MakeAnalyticDepthPlanner()->Plan(r);
  ASSERT_FALSE(bad_gripper.ok());
  EXPECT_EQ(bad_gripper.error().field.rfind("gripper.", 0), 0u) << bad_gripper.error().field;
}

}  // namespace
}  // namespace graspd
