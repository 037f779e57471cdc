// ReconstructCapture on the real instant-ngp fox capture (a fox head on a wall
// plaque, phone frames with COLMAP poses): every other frame, so the test
// stays within seconds.
#include <iostream>

#include <gtest/gtest.h>

#include "core/capture/multi_view_planner.h"
#include "core/pipelines/capture/capture_pipeline.h"
#include "tests/support/phone_capture.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

bool InsideGrown(const OrientedBox& box, const Eigen::Vector3d& p_W, double grow) {
  const Eigen::Vector3d p_B = box.X_FB.inverse() * p_W;
  return (p_B.cwiseAbs() - 0.5 * box.size_m).maxCoeff() <= grow;
}

TEST(CapturePipelineFoxTest, GraspsOnTheFoxAboveItsPlane) {
  GRASPD_REQUIRE_DATA(testing::FoxCaptureDir() / "transforms.json");
  Result<testing::PhoneCapture> capture = testing::LoadFoxCapture();
  ASSERT_TRUE(capture.ok()) << capture.error().ToString();
  CaptureInput input;
  input.frame_id = "fox";
  input.camera = capture->camera;
  for (std::size_t i = 0; i < capture->frames.size(); i += 2) {
    input.frames.push_back(capture->frames[i]);
  }
  const std::unique_ptr<DepthGraspPlanner> planner = MakeAnalyticDepthPlanner();
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, planner.get());
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  for (const StageTiming& t : r->timings) std::cout << t.stage << " " << t.ms << " ms\n";
  std::cout << "sparse " << r->sparse_points << " outliers " << r->outliers_removed << " object "
            << r->object_W.size() << " ground inliers " << r->ground_inliers << " box "
            << r->object_box_W.size_m.transpose() << " grasps " << r->grasps_W.size() << "\n";
  EXPECT_GT(r->sparse_points, 3000u);
  EXPECT_GT(r->ground_inliers, 100u);
  EXPECT_GT(r->object_W.size(), 500u);
  // The fox (with its plaque) is a few decimetres across, not the whole room.
  EXPECT_LT(r->object_box_W.size_m.maxCoeff(), 0.8);
  ASSERT_FALSE(r->grasps_W.empty()) << r->reason;
  for (const Grasp& g : r->grasps_W) {
    EXPECT_TRUE(InsideGrown(r->object_box_W, g.X_FG.translation(), 0.03))
        << g.X_FG.translation().transpose();
    EXPECT_FALSE(GripperReachesBelowPlane(g, input.gripper, r->ground_W));
  }
}

}  // namespace
}  // namespace graspd
