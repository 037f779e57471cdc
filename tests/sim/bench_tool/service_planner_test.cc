// What graspd-sim-bench sends: an organized cloud in the table frame, or RGB-D in the camera frame
// with gravity and the workspace expressed there; and the grasp it takes back, in the world.
#include "sim/bench_tool/service_planner.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/io/packed_cloud.h"
#include "proto/convert/pose_conversion.h"

namespace graspd::sim {
namespace {

class ServicePlannerTest : public ::testing::Test {
 protected:
  ServicePlannerTest() {
    frame_.width_px = 4;
    frame_.height_px = 3;
    frame_.depth_m.assign(12, 0.6f);
    frame_.depth_m[5] = std::nanf("");
    frame_.rgb.assign(36, 100);
    frame_.body_id.assign(12, 0);
    camera_.width_px = 4;
    camera_.height_px = 3;
    camera_.fx_px = camera_.fy_px = 10;
    camera_.cx_px = 1.5;
    camera_.cy_px = 1;
    X_WC_ = LookAt(Eigen::Vector3d(0.1, -0.3, 0.5), Eigen::Vector3d::Zero());
  }
  PlannerInput Input() const { return PlannerInput{&frame_, camera_, X_WC_}; }
  RenderedFrame frame_;
  PinholeCamera camera_;
  Eigen::Isometry3d X_WC_;
};

TEST_F(ServicePlannerTest, CloudInputIsTheFrameInTheTableFrame) {
  ServicePlannerConfig config;
  config.planner = graspd::v1::PLANNER_ANTIPODAL;
  const auto request = BuildPlanRequest(config, Input());
  ASSERT_TRUE(request.has_cloud());
  EXPECT_EQ(request.planner(), graspd::v1::PLANNER_ANTIPODAL);
  EXPECT_EQ(request.cloud().width(), 4u);
  EXPECT_EQ(request.cloud().height(), 3u);
  PackedCloudView view;
  view.width = request.cloud().width();
  view.height = request.cloud().height();
  for (const auto& f : request.cloud().fields()) {
    view.fields.push_back({f.name(), f.offset_bytes(),
                           f.name() == "rgb" ? PackedFieldType::kUint32 : PackedFieldType::kFloat32,
                           1});
  }
  view.point_step_bytes = request.cloud().point_step_bytes();
  view.data = request.cloud().data();
  const auto cloud = UnpackCloud(view);
  ASSERT_TRUE(cloud.ok()) << cloud.error().ToString();
  // Pixel (u=2, v=1) at 0.6 m back-projected and moved into W.
  const Eigen::Vector3d p_C((2 - 1.5) / 10 * 0.6, 0, 0.6);
  const Eigen::Vector3d p_W = X_WC_ * p_C;
  EXPECT_NEAR(cloud.value().points[6].x(), p_W.x(), 1e-5);
  EXPECT_NEAR(cloud.value().points[6].z(), p_W.z(), 1e-5);
  EXPECT_FALSE(std::isfinite(cloud.value().points[5].x()));  // no return stays NaN
  EXPECT_DOUBLE_EQ(request.gravity().z(), -1.0);
  EXPECT_NEAR(request.sensor_origin().y(), -0.3, 1e-12);
  EXPECT_DOUBLE_EQ(request.workspace().max_m().z(), config.workspace_max_W.z());
  EXPECT_DOUBLE_EQ(request.gripper().max_opening_m(), 0.110);
}

TEST_F(ServicePlannerTest, RgbdInputCarriesGravityAndWorkspaceInTheCameraFrame) {
  ServicePlannerConfig config;
  config.input = BenchInput::kRgbd;
  const auto request = BuildPlanRequest(config, Input());
  ASSERT_TRUE(request.has_rgbd());
  EXPECT_EQ(request.rgbd().depth().encoding(), graspd::v1::IMAGE_ENCODING_DEPTH_F32);
  float d = 0;
  std::memcpy(&d, request.rgbd().depth().data().data() + 4 * 6, 4);
  EXPECT_FLOAT_EQ(d, 0.6f);
  EXPECT_EQ(request.rgbd().color().data().size(), 36u);
  EXPECT_DOUBLE_EQ(request.rgbd().intrinsics().fx_px(), 10);
  const Eigen::Vector3d g_C = X_WC_.inverse().linear() * Eigen::Vector3d(0, 0, -1);
  EXPECT_NEAR(request.gravity().x(), g_C.x(), 1e-12);
  EXPECT_NEAR(request.gravity().z(), g_C.z(), 1e-12);
  // The table centre, in C, lies inside the workspace box sent in C.
  const Eigen::Vector3d centre_C = X_WC_.inverse() * Eigen::Vector3d::Zero();
  EXPECT_GT(centre_C.z(), request.workspace().min_m().z());
  EXPECT_LT(centre_C.z(), request.workspace().max_m().z());
}

TEST_F(ServicePlannerTest, TheTopGraspComesBackInTheWorld) {
  ServicePlannerConfig config;
  config.input = BenchInput::kRgbd;
  graspd::v1::PlanGraspsResponse response;
  auto* grasp = response.add_grasps();
  Pose X_CG = Pose::Identity();
  X_CG.translation() = Eigen::Vector3d(0.01, 0.02, 0.6);
  ToProtoPose(X_CG, *grasp->mutable_pose());
  grasp->set_opening_m(0.05);
  grasp->set_approach(graspd::v1::APPROACH_KIND_SIDE);
  response.add_grasps()->set_opening_m(0.09);  // ranked second: ignored
  const PlannerAnswer a = AnswerFromResponse(config, Input(), response);
  ASSERT_TRUE(a.has_grasp);
  EXPECT_TRUE(a.X_WG.isApprox(X_WC_ * X_CG, 1e-9));
  EXPECT_DOUBLE_EQ(a.opening_m, 0.05);
  EXPECT_EQ(a.approach, ApproachKind::kSide);
}

TEST_F(ServicePlannerTest, NoGraspKeepsTheServicesReasons) {
  graspd::v1::PlanGraspsResponse response;
  response.set_reason("no object fits the gripper");
  auto* object = response.add_objects();
  object->set_id(3);
  object->set_no_grasp_reason("too wide");
  const PlannerAnswer a = AnswerFromResponse(ServicePlannerConfig{}, Input(), response);
  EXPECT_FALSE(a.has_grasp);
  EXPECT_FALSE(a.error);
  EXPECT_EQ(a.reason, "no object fits the gripper; object 3: too wide");
}

}  // namespace
}  // namespace graspd::sim
