#include "core/arms/arm_selector.h"

#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace graspd {
namespace {

Pose At(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Grasp GraspAt(double x, double y, double z) {
  Grasp g;
  g.X_FG = At(x, y, z);
  return g;
}

// Two arms on either side of a table at y = +-0.5, reach 0.8 m.
std::vector<ArmDescription> TwoArms(const Eigen::Vector3d& left_hand,
                                    const Eigen::Vector3d& right_hand) {
  std::vector<ArmDescription> arms(2);
  arms[0].name = "left";
  arms[0].X_WBase = At(0.0, 0.5, 0.0);
  arms[0].X_WHand = At(left_hand.x(), left_hand.y(), left_hand.z());
  arms[0].reachable = WorkspaceSphere(Eigen::Vector3d(0.0, 0.5, 0.0), 0.8);
  arms[1].name = "right";
  arms[1].X_WBase = At(0.0, -0.5, 0.0);
  arms[1].X_WHand = At(right_hand.x(), right_hand.y(), right_hand.z());
  arms[1].reachable = WorkspaceSphere(Eigen::Vector3d(0.0, -0.5, 0.0), 0.8);
  return arms;
}

TEST(WorkspaceSphereTest, InsideReachesOutsideSaysHowFar) {
  const ReachabilityTest test = WorkspaceSphere(Eigen::Vector3d(1.0, 0.0, 0.0), 0.5);
  std::string why;
  EXPECT_TRUE(test(At(1.3, 0.0, 0.3), &why));
  EXPECT_FALSE(test(At(1.0, 0.6, 0.0), &why));
  EXPECT_NE(why.find("0.600"), std::string::npos) << why;
  EXPECT_FALSE(test(At(2.0, 0.0, 0.0), nullptr));  // no reason wanted
}

TEST(WorkspaceBoxTest, FacesAreInsideBeyondIsNot) {
  AxisAlignedBox box;
  box.min_m = Eigen::Vector3d(0.0, -0.2, 0.0);
  box.max_m = Eigen::Vector3d(0.6, 0.2, 0.5);
  const ReachabilityTest test = WorkspaceBox(box);
  std::string why;
  EXPECT_TRUE(test(At(0.3, 0.0, 0.2), &why));
  EXPECT_TRUE(test(At(0.6, 0.2, 0.5), &why));
  EXPECT_FALSE(test(At(0.3, 0.25, 0.2), &why));
  EXPECT_NE(why.find("outside the workspace box"), std::string::npos) << why;
}

TEST(ChooseArmTest, ClosestHandWins) {
  // Grasps around (0.4, -0.1, 0.1): the right hand is 0.2 m away, the left 0.6 m.
  const std::vector<Grasp> grasps = {GraspAt(0.4, -0.05, 0.1), GraspAt(0.4, -0.15, 0.1)};
  const auto arms = TwoArms({0.4, 0.5, 0.1}, {0.4, -0.3, 0.1});
  const ArmChoice choice = ChooseArm(arms, grasps);
  ASSERT_TRUE(choice.arm_index.has_value());
  EXPECT_EQ(*choice.arm_index, 1u);
  EXPECT_EQ(*choice.grasp_index, 0u);
  ASSERT_EQ(choice.attempts.size(), 1u);
  EXPECT_EQ(choice.attempts[0].arm, "right");
  EXPECT_NEAR(choice.attempts[0].hand_distance_m, 0.2, 1e-9);
  EXPECT_TRUE(choice.attempts[0].reachable);
  EXPECT_TRUE(choice.reason.empty());
}

TEST(ChooseArmTest, UnreachableClosestFallsBackToTheOther) {
  // The right hand is closest, but the grasp is 1.1 m from its base; the left
  // base is 0.5 m from it.
  const std::vector<Grasp> grasps = {GraspAt(0.0, 0.6, 0.0)};
  auto arms = TwoArms({0.0, 1.5, 0.0}, {0.0, 0.7, 0.0});
  const ArmChoice choice = ChooseArm(arms, grasps);
  ASSERT_TRUE(choice.arm_index.has_value());
  EXPECT_EQ(*choice.arm_index, 0u);
  EXPECT_EQ(*choice.grasp_index, 0u);
  ASSERT_EQ(choice.attempts.size(), 2u);
  EXPECT_EQ(choice.attempts[0].arm, "right");
  EXPECT_FALSE(choice.attempts[0].reachable);
  EXPECT_NE(choice.attempts[0].reason.find("beyond 0.800 m"), std::string::npos)
      << choice.attempts[0].reason;
  EXPECT_EQ(choice.attempts[1].arm, "left");
  EXPECT_TRUE(choice.attempts[1].reachable);
}

TEST(ChooseArmTest, NeitherReachesGivesNoArmWithBothReasons) {
  const std::vector<Grasp> grasps = {GraspAt(3.0, 0.0, 0.0), GraspAt(3.1, 0.0, 0.0)};
  const auto arms = TwoArms({0.0, 0.3, 0.0}, {0.0, -0.3, 0.0});
  const ArmChoice choice = ChooseArm(arms, grasps);
  EXPECT_FALSE(choice.arm_index.has_value());
  EXPECT_FALSE(choice.grasp_index.has_value());
  ASSERT_EQ(choice.attempts.size(), 2u);
  EXPECT_NE(choice.reason.find("arm 'left'"), std::string::npos) << choice.reason;
  EXPECT_NE(choice.reason.find("arm 'right'"), std::string::npos) << choice.reason;
  EXPECT_NE(choice.reason.find("none of 2 grasps reachable"), std::string::npos) << choice.reason;
}

TEST(ChooseArmTest, NoGraspsOrNoArmsSayWhy) {
  const ArmChoice no_grasps = ChooseArm(TwoArms({0, 0.3, 0}, {0, -0.3, 0}), {});
  EXPECT_FALSE(no_grasps.arm_index.has_value());
  EXPECT_TRUE(no_grasps.attempts.empty());
  EXPECT_NE(no_grasps.reason.find("no grasps"), std::string::npos) << no_grasps.reason;

  const ArmChoice no_arms = ChooseArm({}, {GraspAt(0, 0, 0)});
  EXPECT_FALSE(no_arms.arm_index.has_value());
  EXPECT_NE(no_arms.reason.find("no arms"), std::string::npos) << no_arms.reason;
}

TEST(ChooseArmTest, GraspIndexIsTheBestRankedReachable) {
  // Best-ranked first: grasp 0 and 1 are out of the right arm's box, 2 and 3 inside.
  AxisAlignedBox box;
  box.min_m = Eigen::Vector3d(0.0, -0.5, 0.0);
  box.max_m = Eigen::Vector3d(0.5, 0.0, 0.5);
  std::vector<ArmDescription> arms(1);
  arms[0].name = "right";
  arms[0].reachable = WorkspaceBox(box);
  const std::vector<Grasp> grasps = {GraspAt(0.2, 0.1, 0.1), GraspAt(0.7, -0.1, 0.1),
                                     GraspAt(0.2, -0.1, 0.1), GraspAt(0.3, -0.2, 0.1)};
  const ArmChoice choice = ChooseArm(arms, grasps);
  ASSERT_TRUE(choice.arm_index.has_value());
  EXPECT_EQ(*choice.grasp_index, 2u);
}

TEST(ChooseArmTest, MissingTestAndNonFiniteGraspsAreUnreachable) {
  std::vector<ArmDescription> arms = TwoArms({0, 0.3, 0}, {0, -0.3, 0});
  arms[0].reachable = nullptr;
  Grasp bad = GraspAt(0.0, -0.4, 0.0);
  bad.X_FG.translation().x() = std::numeric_limits<double>::quiet_NaN();
  // The NaN grasp is ranked first; the right arm skips it for the finite one.
  const ArmChoice choice = ChooseArm(arms, {bad, GraspAt(0.0, -0.4, 0.0)});
  ASSERT_TRUE(choice.arm_index.has_value());
  EXPECT_EQ(*choice.arm_index, 1u);
  EXPECT_EQ(*choice.grasp_index, 1u);

  const ArmChoice only_left = ChooseArm({arms[0]}, {GraspAt(0.0, 0.4, 0.0)});
  EXPECT_FALSE(only_left.arm_index.has_value());
  EXPECT_NE(only_left.reason.find("no reachability test"), std::string::npos) << only_left.reason;
}

}  // namespace
}  // namespace graspd
