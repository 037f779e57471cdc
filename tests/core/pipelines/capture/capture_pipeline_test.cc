// ReconstructCapture on synthetic capture clouds (the real fox capture is in
// capture_pipeline_fox_test.cc).
#include "core/pipelines/capture/capture_pipeline.h"

#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "core/capture/multi_view_planner.h"
#include "tests/core/capture/sfm/synthetic_capture.h"

namespace graspd {
namespace {

using testing::MakeSyntheticCapture;
using testing::SyntheticCapture;

CaptureInput InputOf(const SyntheticCapture& s) {
  CaptureInput input;
  input.frame_id = "W";
  input.cloud_W = s.cloud_W;
  for (const Pose& X : s.cameras_W) {
    CaptureFrame f;
    f.X_WC = X;
    input.frames.push_back(f);
  }
  return input;
}

bool InsideGrown(const OrientedBox& box, const Eigen::Vector3d& p_W, double grow) {
  const Eigen::Vector3d p_B = box.X_FB.inverse() * p_W;
  return (p_B.cwiseAbs() - 0.5 * box.size_m).maxCoeff() <= grow;
}

void ExpectGraspsOnTheBox(const CaptureResult& r, const SyntheticCapture& s, const Gripper& g) {
  ASSERT_FALSE(r.grasps_W.empty()) << r.reason;
  for (const Grasp& grasp : r.grasps_W) {
    EXPECT_TRUE(InsideGrown(s.box_W, grasp.X_FG.translation(), 0.02))
        << grasp.X_FG.translation().transpose();
    EXPECT_FALSE(GripperReachesBelowPlane(grasp, g, r.ground_W));
  }
  for (std::size_t i = 1; i < r.grasps_W.size(); ++i) {
    EXPECT_GE(r.grasps_W[i - 1].score, r.grasps_W[i].score);
  }
}

TEST(CapturePipelineTest, BoxOnATableGivesGraspsOnTheBoxFromEveryView) {
  const SyntheticCapture s = MakeSyntheticCapture(true);
  const CaptureInput input = InputOf(s);
  const std::unique_ptr<DepthGraspPlanner> planner = MakeAnalyticDepthPlanner();
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, planner.get());
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (const StageTiming& t : r->timings) std::cout << t.stage << " " << t.ms << " ms\n";
  for (const CaptureViewGrasps& v : r->views) {
    std::cout << v.view << ": render " << v.render_ms << " inpaint " << v.inpaint_ms << " plan "
              << v.plan_ms << " ms, holes " << v.hole_pixels << ", candidates " << v.candidates
              << ", below plane " << v.rejected_below_plane << ", kept " << v.grasps_W.size() << " "
              << v.reason << "\n";
  }
  EXPECT_EQ(r->sparse_points, s.cloud_W.size());
  EXPECT_NEAR(r->ground_W.normal.z(), 1.0, 1e-3);
  EXPECT_NEAR(r->ground_W.d, 0.0, 1e-3);
  EXPECT_GE(r->outliers_removed, 250u);  // the 300 uniform outliers, nearly all
  // The object: the box, not the clutter in the corner.
  ASSERT_GT(r->object_W.size(), 1000u);
  for (const Eigen::Vector3f& p : r->object_W.points) {
    EXPECT_TRUE(InsideGrown(s.box_W, p.cast<double>(), 0.005)) << p.transpose();
  }
  EXPECT_NEAR(r->object_box_W.size_m.maxCoeff(), 0.08, 0.01);
  ASSERT_EQ(r->views.size(), 9u);
  EXPECT_EQ(r->views[0].view, "top");
  std::size_t views_with_grasps = 0;
  for (const CaptureViewGrasps& v : r->views) {
    views_with_grasps += v.grasps_W.empty() ? 0 : 1;
    EXPECT_LE(v.grasps_W.size(), 4u);
  }
  EXPECT_GE(views_with_grasps, 5u);
  ExpectGraspsOnTheBox(*r, s, input.gripper);
  EXPECT_TRUE(r->reason.empty());
  bool has_render = false;
  for (const StageTiming& t : r->timings) has_render |= t.stage == "render";
  EXPECT_TRUE(has_render);
}

TEST(CapturePipelineTest, AntipodalSamplerWithoutAPlanner) {
  const SyntheticCapture s = MakeSyntheticCapture(true);
  const CaptureInput input = InputOf(s);
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->views.size(), 1u);
  EXPECT_EQ(r->views[0].view, "antipodal");
  ExpectGraspsOnTheBox(*r, s, input.gripper);
}

TEST(CapturePipelineTest, BlankWallIsOkWithNoGraspsAndAReason) {
  const SyntheticCapture s = MakeSyntheticCapture(false);
  const std::unique_ptr<DepthGraspPlanner> planner = MakeAnalyticDepthPlanner();
  Result<CaptureResult> r = ReconstructCapture(InputOf(s), CaptureOptions{}, planner.get());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->grasps_W.empty());
  EXPECT_TRUE(r->object_W.empty());
  EXPECT_NE(r->reason.find("blank wall"), std::string::npos) << r->reason;
  EXPECT_GT(r->ground_inliers, 20000u);
}

TEST(CapturePipelineTest, WithoutCamerasTheNormalPointsToTheObjects) {
  const SyntheticCapture s = MakeSyntheticCapture(true);
  CaptureInput input = InputOf(s);
  input.frames.clear();
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_NEAR(r->ground_W.normal.z(), 1.0, 1e-3);
  EXPECT_FALSE(r->object_W.empty());  // the largest cluster (the box, not the clutter)
}

TEST(CapturePipelineTest, EmptyOrNonFiniteCloudIsInvalidArgument) {
  CaptureInput input;
  input.cloud_W = PointCloud{};
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(r.error().field, "cloud");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  input.cloud_W = PointCloud::Unorganized({Eigen::Vector3f(nan, 0, 0)});
  r = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "cloud");
}

TEST(CapturePipelineTest, BadGripperAndOptionsAreNamed) {
  const SyntheticCapture s = MakeSyntheticCapture(false);
  CaptureInput input = InputOf(s);
  input.gripper.finger_depth_m = -1;
  Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field.rfind("gripper.", 0), 0u) << r.error().field;
  input = InputOf(s);
  CaptureOptions options;
  options.cleaning.knn_k = 0;
  r = ReconstructCapture(input, options, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "cleaning.knn_k");
  options = {};
  options.views.view_count = 0;
  r = ReconstructCapture(input, options, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "views.view_count");
}

// PlanCaptureCloud is ReconstructCapture after the cloud (PlanGrasps'
// PLANNER_MULTI_VIEW calls it): the same object, ground and grasps from the
// same cloud and cameras; a workspace keeps only what is inside it.
TEST(CapturePipelineTest, PlanCaptureCloudIsReconstructCaptureFromTheCloud) {
  const SyntheticCapture s = MakeSyntheticCapture(true);
  const CaptureInput input = InputOf(s);
  Result<CaptureResult> whole = ReconstructCapture(input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  CaptureCloudInput cloud_input;
  cloud_input.frame_id = "W";
  cloud_input.X_WC = s.cameras_W;
  cloud_input.gripper = input.gripper;
  Result<CaptureResult> r = PlanCaptureCloud(s.cloud_W, cloud_input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->sparse_points, whole->sparse_points);
  EXPECT_EQ(r->object_W.size(), whole->object_W.size());
  EXPECT_EQ(r->ground_inliers, whole->ground_inliers);
  EXPECT_TRUE(r->object_box_W.X_FB.isApprox(whole->object_box_W.X_FB, 1e-9));
  ASSERT_EQ(r->grasps_W.size(), whole->grasps_W.size());
  for (std::size_t i = 0; i < r->grasps_W.size(); ++i) {
    EXPECT_TRUE(r->grasps_W[i].X_FG.isApprox(whole->grasps_W[i].X_FG, 1e-9)) << i;
  }
  ExpectGraspsOnTheBox(*r, s, input.gripper);

  // A workspace around the box and a strip of the table: the box's points and
  // the grasps stay, the clutter elsewhere is gone.
  const Eigen::Vector3d centre = s.box_W.X_FB.translation();
  cloud_input.workspace_W = AxisAlignedBox{centre - Eigen::Vector3d(0.2, 0.2, 0.2),
                                           centre + Eigen::Vector3d(0.2, 0.2, 0.2)};
  Result<CaptureResult> cropped =
      PlanCaptureCloud(s.cloud_W, cloud_input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(cropped.ok()) << cropped.error().message;
  EXPECT_LT(cropped->sparse_points, whole->sparse_points);
  ExpectGraspsOnTheBox(*cropped, s, input.gripper);
  cloud_input.workspace_W =
      AxisAlignedBox{Eigen::Vector3d::Constant(50.0), Eigen::Vector3d::Constant(51.0)};
  Result<CaptureResult> empty = PlanCaptureCloud(s.cloud_W, cloud_input, CaptureOptions{}, nullptr);
  ASSERT_TRUE(empty.ok()) << empty.error().message;
  EXPECT_EQ(empty->sparse_points, 0u);
  EXPECT_TRUE(empty->grasps_W.empty());
  EXPECT_EQ(empty->reason, "no finite point inside the workspace");
}

TEST(CapturePipelineTest, StopTokenCancels) {
  const SyntheticCapture s = MakeSyntheticCapture(true);
  const StopToken stop([] { return std::optional<ErrorCode>(ErrorCode::kCancelled); });
  Result<CaptureResult> r = ReconstructCapture(InputOf(s), CaptureOptions{}, nullptr, stop);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace graspd
