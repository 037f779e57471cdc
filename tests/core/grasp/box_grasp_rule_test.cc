#include "core/grasp/box_grasp_rule.h"

#include <gtest/gtest.h>

namespace graspd {
namespace {

// A box standing on a table whose normal is +z, seen from the sensor at the origin.
BoxGraspInput BoxAt(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  BoxGraspInput in;
  in.box.size_m = size;
  in.box.X_FB.translation() = centre;
  in.centroid_F = centre;
  in.up_F = Eigen::Vector3d::UnitZ();
  in.sensor_origin_F = Eigen::Vector3d(0, 0, 0.5);
  in.object_id = 7;
  return in;
}

void ExpectRightHandedGraspFrame(const Grasp& g) {
  const Eigen::Matrix3d R = g.X_FG.linear();
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-9));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
  EXPECT_TRUE(R.col(1).isApprox(R.col(2).cross(R.col(0)), 1e-9));
}

TEST(BoxGraspRuleTest, FlatObjectIsGraspedFromTheTopAcrossItsNarrowSide) {
  Gripper gripper;
  auto r = PlanBoxGrasps(BoxAt({0.06, 0.04, 0.02}, {0.5, 0, 0}), gripper);
  ASSERT_EQ(r.grasps.size(), 2u);
  const Grasp& g = r.grasps.front();
  EXPECT_EQ(g.approach, ApproachKind::kTop);
  EXPECT_TRUE(g.X_FG.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(std::abs(g.X_FG.linear().col(0).y()), 1.0, 1e-9);  // closes across y (0.04)
  EXPECT_NEAR(g.opening_m, 0.04 + gripper.opening_margin_m, 1e-12);
  EXPECT_TRUE(g.X_FG.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_EQ(g.object_id, 7u);
  EXPECT_DOUBLE_EQ(g.force_n, gripper.max_force_n);
  EXPECT_GT(g.score, r.grasps[1].score);
  ExpectRightHandedGraspFrame(g);
}

TEST(BoxGraspRuleTest, TallObjectIsGraspedFromTheSensorSide) {
  Gripper gripper;
  auto r = PlanBoxGrasps(BoxAt({0.07, 0.05, 0.12}, {0.5, 0.0, 0.0}), gripper);
  ASSERT_FALSE(r.grasps.empty());
  const Grasp& g = r.grasps.front();
  EXPECT_EQ(g.approach, ApproachKind::kSide);
  const Eigen::Vector3d approach = g.X_FG.linear().col(2);
  EXPECT_NEAR(approach.z(), 0.0, 1e-9);  // horizontal
  EXPECT_GT(approach.x(), 0.9);          // away from the sensor, into the object
  EXPECT_NEAR(g.opening_m, 0.05 + gripper.opening_margin_m, 1e-12);
  ExpectRightHandedGraspFrame(g);
}

TEST(BoxGraspRuleTest, TooWideObjectGetsNoGraspAndAReason) {
  Gripper gripper;
  gripper.max_opening_m = 0.085;
  auto r = PlanBoxGrasps(BoxAt({0.3, 0.2, 0.1}, {0.5, 0, 0}), gripper);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.no_grasp_reason.find("exceeds the gripper's maximum opening of 8.5 cm"),
            std::string::npos)
      << r.no_grasp_reason;
}

TEST(BoxGraspRuleTest, OnlyTheAxisThatFitsIsOffered) {
  Gripper gripper;
  gripper.max_opening_m = 0.085;
  auto r = PlanBoxGrasps(BoxAt({0.2, 0.05, 0.03}, {0.5, 0, 0}), gripper);
  ASSERT_EQ(r.grasps.size(), 1u);
  EXPECT_NEAR(r.grasps[0].opening_m, 0.06, 1e-12);
}

TEST(GripperTest, ValidationNamesTheField) {
  Gripper g;
  EXPECT_FALSE(ValidateGripper(g, "gripper").has_value());
  g.max_opening_m = -0.1;
  auto e = ValidateGripper(g, "gripper");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "gripper.max_opening_m");
  EXPECT_EQ(e->code, ErrorCode::kInvalidArgument);
  g = Gripper{};
  g.finger_depth_m = std::nan("");
  EXPECT_EQ(ValidateGripper(g, "gripper")->field, "gripper.finger_depth_m");
  g = Gripper{};
  g.min_opening_m = 0.2;
  EXPECT_EQ(ValidateGripper(g, "gripper")->field, "gripper.min_opening_m");
}

}  // namespace
}  // namespace graspd
