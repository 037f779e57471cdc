// The simulator judged before any planner: hand-made grasps on a hand-made box.
#include "sim/protocol/grasp_execution.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/sim/support/box_object.h"
#include "tests/support/test_data.h"

namespace graspd::sim {
namespace {

// A 5 x 8 x 6 cm box of 200 g, settled on the table at the origin.
class BoxGraspTest : public ::testing::Test {
 protected:
  BoxGraspTest() : box_(testing::BoxObject(0.05, 0.08, 0.06, 0.2)), world_(PhysicsConfig{}) {
    handle_ = world_.AddObject(box_, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.001)));
    world_.Settle(2.0);
  }
  // Top-down grasp: approach -z_W, closing along x_W (the box's 5 cm side), centre at height z.
  static Eigen::Isometry3d TopGrasp(double z) {
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_WG.translation() = Eigen::Vector3d(0, 0, z);
    return X_WG;
  }
  ObjectModel box_;
  PhysicsWorld world_;
  int handle_ = -1;
  HandConfig hand_;
};

TEST_F(BoxGraspTest, TheBoxSettlesFlatOnTheTable) {
  EXPECT_NEAR(world_.ObjectPose(handle_).translation().z(), 0.0, 0.002);
  EXPECT_TRUE(world_.AtRest());
}

TEST_F(BoxGraspTest, ACentredGraspAcrossTheNarrowSideLiftsIt) {
  // Fingertips 3.5 cm above the table: the 4 cm fingers hold the box's upper 2.5 cm and the palm
  // stays 1.5 cm above its top.
  const GraspExecution e = ExecuteGrasp(world_, hand_, TopGrasp(0.035), 0.07, ApproachKind::kTop);
  EXPECT_EQ(e.outcome, GraspOutcome::kSuccess) << GraspOutcomeName(e.outcome);
  EXPECT_EQ(e.held_object, handle_);
  EXPECT_EQ(e.intended_object, handle_);
  EXPECT_NEAR(e.closed_opening_m, 0.05, 0.004);  // the fingers stopped on the box, not inside it
  EXPECT_GT(world_.ObjectPose(handle_).translation().z(), 0.08);  // up by the 10 cm lift
  EXPECT_GT(e.simulated_s, 2.0);                                  // close + 1 s lift + 1 s hold
}

TEST_F(BoxGraspTest, AShallowGraspNearTheTopStillHolds) {
  // Fingertips 8 mm below the top face: Coulomb friction does not depend on the contact's area,
  // and 2 x 0.5 x 40 N is 20 times the box's weight.
  for (double z : {0.052, 0.045}) {
    const GraspExecution e = ExecuteGrasp(world_, hand_, TopGrasp(z), 0.07, ApproachKind::kTop);
    EXPECT_EQ(e.outcome, GraspOutcome::kSuccess)
        << z << " " << GraspOutcomeName(e.outcome) << " closed " << e.closed_opening_m;
    world_.Settle(3.0);
  }
}

TEST_F(BoxGraspTest, AnOpeningNarrowerThanTheBoxCollidesOnApproach) {
  const GraspExecution e = ExecuteGrasp(world_, hand_, TopGrasp(0.035), 0.04, ApproachKind::kTop);
  EXPECT_EQ(e.outcome, GraspOutcome::kCollisionOnApproach) << GraspOutcomeName(e.outcome);
  EXPECT_NEAR(world_.ObjectPose(handle_).translation().z(), 0.0, 0.002);  // never touched
}

TEST_F(BoxGraspTest, AGraspAboveTheObjectHasNothingBetweenTheFingers) {
  const GraspExecution e =
      ExecuteGrasp(world_, hand_, TopGrasp(0.06 + 0.05), 0.07, ApproachKind::kTop);
  EXPECT_EQ(e.outcome, GraspOutcome::kNothingBetweenFingers) << GraspOutcomeName(e.outcome);
  EXPECT_LT(e.closed_opening_m, 0.002);
}

TEST_F(BoxGraspTest, AGraspReachingBelowTheTableFailsBeforeClosing) {
  const GraspExecution e = ExecuteGrasp(world_, hand_, TopGrasp(-0.01), 0.07, ApproachKind::kTop);
  EXPECT_TRUE(e.outcome == GraspOutcome::kCollisionOnApproach ||
              e.outcome == GraspOutcome::kCollisionAtPreGrasp)
      << GraspOutcomeName(e.outcome);
}

TEST_F(BoxGraspTest, APreGraspInsideTheBoxFailsThere) {
  // Approach from below the table upward: the pre-grasp (5 cm back along -z) is under the table.
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d(0, 0, 0.01);
  const GraspExecution e = ExecuteGrasp(world_, hand_, X_WG, 0.07, ApproachKind::kSide);
  EXPECT_EQ(e.outcome, GraspOutcome::kCollisionAtPreGrasp) << GraspOutcomeName(e.outcome);
}

TEST_F(BoxGraspTest, ASideGraspLiftsStraightUp) {
  // Approach along +y_W at mid-height, closing along x_W.
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear().col(0) = Eigen::Vector3d::UnitX();
  X_WG.linear().col(2) = Eigen::Vector3d::UnitY();
  X_WG.linear().col(1) = X_WG.linear().col(2).cross(X_WG.linear().col(0));
  X_WG.translation() = Eigen::Vector3d(0, -0.01, 0.03);
  const Eigen::Vector3d before = world_.ObjectPose(handle_).translation();
  const GraspExecution e = ExecuteGrasp(world_, hand_, X_WG, 0.07, ApproachKind::kSide);
  EXPECT_EQ(e.outcome, GraspOutcome::kSuccess) << GraspOutcomeName(e.outcome);
  const Eigen::Vector3d after = world_.ObjectPose(handle_).translation();
  EXPECT_GT(after.z() - before.z(), 0.08);
  EXPECT_LT(std::abs(after.y() - before.y()), 0.02);
}

TEST(GraspExecutionYawTest, ACentredGraspLiftsTheBoxAtAnyYaw) {
  for (double yaw : {0.3, 0.8, 2.4}) {
    PhysicsWorld world(PhysicsConfig{});
    const ObjectModel box = testing::BoxObject(0.05, 0.08, 0.06, 0.2);
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_WO.translation() = Eigen::Vector3d(0.03, -0.02, 0.001);
    const int handle = world.AddObject(box, X_WO);
    world.Settle(2.0);
    Eigen::Isometry3d X_WG = X_WO;
    X_WG.linear() =
        X_WO.linear() *
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_WG.translation().z() = 0.035;
    const GraspExecution e = ExecuteGrasp(world, HandConfig{}, X_WG, 0.07, ApproachKind::kTop);
    EXPECT_EQ(e.outcome, GraspOutcome::kSuccess)
        << "yaw " << yaw << ": " << GraspOutcomeName(e.outcome);
    EXPECT_NEAR(e.closed_opening_m, 0.05, 0.004) << "yaw " << yaw;
    EXPECT_GT(world.ObjectPose(handle).translation().z(), 0.08) << "yaw " << yaw;
  }
}

TEST(GraspExecutionFrictionTest, AHeavyBoxSlipsWhenFrictionCannotHoldIt) {
  // 2 x mu x F = 2 x 0.05 x 40 N = 4 N < 2 kg x 9.81: the weight wins.
  PhysicsConfig physics;
  physics.friction = 0.05;
  PhysicsWorld world(physics);
  const ObjectModel box = testing::BoxObject(0.05, 0.08, 0.06, 2.0);
  const int handle = world.AddObject(box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.001)));
  world.Settle(2.0);
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X_WG.translation() = Eigen::Vector3d(0, 0, 0.035);
  const GraspExecution e = ExecuteGrasp(world, HandConfig{}, X_WG, 0.07, ApproachKind::kTop);
  EXPECT_TRUE(e.outcome == GraspOutcome::kSlippedDuringLift ||
              e.outcome == GraspOutcome::kDroppedDuringHold)
      << GraspOutcomeName(e.outcome);
  EXPECT_LT(world.ObjectPose(handle).translation().z(), 0.05);
}

// A real V-HACD hull: the chips can lying on its side, held across its diameter by a top grasp
// whose fingertips reach its equator or stop 1 cm above it (contact normals 15 degrees from the
// closing axis, inside the friction cone of mu = 0.5); with the fingertips 1 cm below the
// equator the palm meets the can's top first.
TEST(GraspExecutionYcbTest, AChipsCanHeldByItsFingertipsAboveTheEquatorHolds) {
  const auto folder = graspd::testing::DataPath("meshes/ycb/YcbChipsCan");
  GRASPD_REQUIRE_DATA(folder);
  auto can = LoadObjectFolder(folder.string());
  ASSERT_TRUE(can.ok()) << can.error().ToString();
  for (const auto& [above_m, expected] : {std::pair{0.0, GraspOutcome::kSuccess},
                                          {0.01, GraspOutcome::kSuccess},
                                          {-0.01, GraspOutcome::kCollisionOnApproach}}) {
    PhysicsWorld world(PhysicsConfig{});
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    X_WO.linear() =
        Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X_WO.translation() = Eigen::Vector3d(0, 0.12, 0.05);
    const int h = world.AddObject(can.value(), X_WO);
    world.Settle(3.0);
    Eigen::Vector3d lo, hi;
    world.ObjectBounds(h, &lo, &hi);
    Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
    X_WG.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X_WG.translation() = (lo + hi) / 2 + Eigen::Vector3d(0, 0, above_m);
    const GraspExecution e = ExecuteGrasp(world, HandConfig{}, X_WG, 0.1, ApproachKind::kTop);
    EXPECT_EQ(e.outcome, expected) << above_m << ": " << GraspOutcomeName(e.outcome);
  }
}

TEST(GraspExecutionTest, OutcomeNamesAreTheIssuesWords) {
  EXPECT_STREQ(GraspOutcomeName(GraspOutcome::kCollisionAtPreGrasp), "collision at pre-grasp");
  EXPECT_STREQ(GraspOutcomeName(GraspOutcome::kNothingBetweenFingers),
               "nothing between the fingers");
  EXPECT_STREQ(GraspOutcomeName(GraspOutcome::kAnotherObjectLifted), "another object lifted");
}

}  // namespace
}  // namespace graspd::sim
