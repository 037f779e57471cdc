#include "robot_bridge/motion/pick_plan.h"

#include "robot_bridge/motion/trajectory_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace graspd {
namespace {

constexpr double kPi = 3.14159265358979323846;
const JointVector kHome{0, -1.5708, 1.5708, -1.5708, -1.5708, 0};

ArmSafetyConfig CellSafety() {
  ArmSafetyConfig config;
  config.workspace_W.min_m = Eigen::Vector3d(-1.0, -1.0, -0.05);
  config.workspace_W.max_m = Eigen::Vector3d(1.0, 1.0, 1.0);
  config.X_FT.translation() = Eigen::Vector3d(0, 0, 0.2);
  config.cell_caps = {1.0, 8.0, 0.5};
  return config;
}

// Top-down at p_W with the fingers closing along `closing` (horizontal).
Grasp TopDown(const Eigen::Vector3d& p_W, const Eigen::Vector3d& closing) {
  Grasp g;
  g.X_FG.linear().col(2) = -Eigen::Vector3d::UnitZ();
  g.X_FG.linear().col(0) = closing.normalized();
  g.X_FG.linear().col(1) = g.X_FG.linear().col(2).cross(g.X_FG.linear().col(0));
  g.X_FG.translation() = p_W;
  g.opening_m = 0.02;
  g.force_n = 1.0;
  return g;
}

Pose ToolAt(const JointVector& q) { return ToolPoseInWorld(CellSafety(), q); }

TEST(PlanPickTest, EverySegmentIsCheckedAndJoinsTheNext) {
  const ArmSafetyConfig safety = CellSafety();
  PickJobSpec job;
  job.place_W = TopDown({-0.3, -0.4, 0.06}, {1, 0, 0}).X_FG;
  const Grasp grasp = TopDown({-0.5, -0.1, 0.05}, {1, 0, 0});
  const Result<PickPlan> plan =
      PlanPick(job, grasp, kHome, safety, GripperRange{0.01, 0.16, 3, 120});
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_DOUBLE_EQ(plan->opening_m, 0.02);
  EXPECT_DOUBLE_EQ(plan->force_n, 3.0);  // 1 N clamped up to the gripper's minimum
  ASSERT_TRUE(plan->place);
  JointVector q = kHome;
  for (const JointTrajectory* t : {&plan->to_pregrasp, &plan->approach, &plan->lift,
                                   &plan->to_above_place, &plan->place_down, &plan->place_up}) {
    EXPECT_EQ(CheckTrajectory(*t, safety, EffectiveCaps(safety), q), std::nullopt);
    q = t->back().q;
  }
  EXPECT_EQ(plan->retreat.front().q, plan->approach.back().q);
  EXPECT_EQ(plan->retreat.back().q, plan->approach.front().q);
  // The approach ends at the grasp pose, orientation included.
  const Pose X_WT = ToolAt(plan->approach.back().q);
  EXPECT_LT((X_WT.matrix() - grasp.X_FG.matrix()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PlanPickTest, TurnsTheGraspHalfATurnWhenTheWristCannotReachIt) {
  ArmSafetyConfig safety = CellSafety();
  const Grasp grasp = TopDown({-0.5, -0.1, 0.05}, {1, 0, 0});
  const Pose X_WG_turned = grasp.X_FG * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ());
  const Pose X_TF = safety.X_FT.inverse();
  // The arm waits at the turned grasp's pre-grasp and its joints may move
  // only ±0.5 rad from there, where no solution of the grasp as given lies.
  const std::optional<JointVector> q_now =
      UrNearestInverseKinematics(X_WG_turned * Eigen::Translation3d(0, 0, -0.08) * X_TF, kHome);
  ASSERT_TRUE(q_now.has_value());
  for (const JointVector& q : UrInverseKinematics(grasp.X_FG * X_TF)) {
    double farthest = 0;
    for (int j = 0; j < 6; ++j) {
      farthest = std::max(farthest, std::abs(std::remainder(q[j] - (*q_now)[j], 2 * kPi)));
    }
    ASSERT_GT(farthest, 0.6);
  }
  for (int j = 0; j < 6; ++j) {
    safety.joint_limits.min_q[j] = (*q_now)[j] - 0.5;
    safety.joint_limits.max_q[j] = (*q_now)[j] + 0.5;
  }

  const Result<PickPlan> plan = PlanPick(PickJobSpec{}, grasp, *q_now, safety, GripperRange{});
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  const Pose X_WT = ToolAt(plan->approach.back().q);
  EXPECT_LT((X_WT.matrix() - X_WG_turned.matrix()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(PlanPickTest, AnUnsafeGraspNamesTheSegment) {
  PickJobSpec job;
  const Grasp low = TopDown({-0.5, -0.1, 0.004}, {1, 0, 0});  // inside the table clearance
  const Result<PickPlan> plan = PlanPick(job, low, kHome, CellSafety(), GripperRange{});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().field, "grasp");
  EXPECT_NE(plan.error().message.find("below the table"), std::string::npos);

  // A pre-grasp above the workspace box's ceiling.
  ArmSafetyConfig boxed = CellSafety();
  boxed.workspace_W.max_m.z() = 0.12;
  const Result<PickPlan> high =
      PlanPick(job, TopDown({-0.5, -0.1, 0.05}, {1, 0, 0}), kHome, boxed, GripperRange{});
  ASSERT_FALSE(high.ok());
  EXPECT_EQ(high.error().field, "pregrasp");  // 0.13 m, above the box's 0.12 m

  job.place_W = TopDown({-1.5, 0.0, 0.1}, {1, 0, 0}).X_FG;  // out of reach
  const Result<PickPlan> unreachable_place =
      PlanPick(job, TopDown({-0.5, -0.1, 0.05}, {1, 0, 0}), kHome, CellSafety(), GripperRange{});
  ASSERT_FALSE(unreachable_place.ok());
  EXPECT_EQ(unreachable_place.error().field, "place_above");
}

TEST(PlanPickTest, AnotherBranchIsUsedWhenTheNearestSweepsOutOfTheWorkspace) {
  // The arm starts turned half a turn (tool at about (0.49, 0.11, 0.23)); the
  // pre-grasp at (-0.5, -0.1, 0.13) is nearest in joints by folding the arm
  // back over the base, which lifts the tool to ~0.43 m, above a 0.35 m
  // ceiling; swinging the base round instead stays low.
  ArmSafetyConfig safety = CellSafety();
  safety.workspace_W.max_m.z() = 0.35;
  JointVector q_now = kHome;
  q_now[0] = kPi;
  ASSERT_EQ(CheckToolCentre(safety, ToolAt(q_now).translation(), "start"), std::nullopt);
  const Grasp grasp = TopDown({-0.5, -0.1, 0.05}, {1, 0, 0});
  const Pose X_BF_pre = grasp.X_FG * Eigen::Translation3d(0, 0, -0.08) * safety.X_FT.inverse();
  const std::optional<JointVector> nearest = UrNearestInverseKinematics(X_BF_pre, q_now);
  ASSERT_TRUE(nearest.has_value());
  const Result<JointTrajectory> naive =
      PlanJointMove(q_now, *nearest, safety, EffectiveCaps(safety), 0.5);
  ASSERT_TRUE(naive.ok());
  const MaybeError swept = CheckTrajectory(*naive, safety, EffectiveCaps(safety), q_now);
  ASSERT_TRUE(swept.has_value());
  EXPECT_NE(swept->message.find("outside the workspace box"), std::string::npos);

  const Result<PickPlan> plan = PlanPick(PickJobSpec{}, grasp, q_now, safety, {});
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_NE(plan->to_pregrasp.back().q, *nearest);
  EXPECT_EQ(CheckTrajectory(plan->to_pregrasp, safety, EffectiveCaps(safety), q_now), std::nullopt);
}

// Finding 4: the plan is checked as one chain from the arm's joints, not
// each segment from its own first waypoint.
TEST(CheckPickPlanTest, EverySegmentMustStartWhereThePreviousEnds) {
  const ArmSafetyConfig safety = CellSafety();
  PickJobSpec job;
  job.place_W = TopDown({-0.3, -0.4, 0.06}, {1, 0, 0}).X_FG;
  Result<PickPlan> plan =
      PlanPick(job, TopDown({-0.5, -0.1, 0.05}, {1, 0, 0}), kHome, safety, GripperRange{});
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_EQ(CheckPickPlan(*plan, kHome, safety, std::nullopt), std::nullopt);

  // The arm is not where the plan starts.
  JointVector moved = kHome;
  moved[2] += 0.01;
  MaybeError elsewhere = CheckPickPlan(*plan, moved, safety, std::nullopt);
  ASSERT_TRUE(elsewhere.has_value());
  EXPECT_EQ(elsewhere->field, "pregrasp[0].q[2]");

  // A segment that jumps 0.01 rad from where the one before it ends.
  for (JointTrajectoryPoint& point : plan->place_down) point.q[0] += 0.01;
  MaybeError jump = CheckPickPlan(*plan, kHome, safety, std::nullopt);
  ASSERT_TRUE(jump.has_value());
  EXPECT_EQ(jump->field, "place_down[0].q[0]");
  EXPECT_NE(jump->message.find("away from the arm's current joints"), std::string::npos);
}

// Finding 12: the held object's box is checked from the grasp to the place.
TEST(PlanPickTest, TheHeldObjectMustNotBePlacedIntoTheTable) {
  const ArmSafetyConfig safety = CellSafety();
  const Grasp grasp = TopDown({-0.5, -0.1, 0.05}, {1, 0, 0});
  PickJobSpec job;
  OrientedBox box;  // 10 cm tall, standing on the table under the grasp
  box.X_FB.translation() = Eigen::Vector3d(-0.5, -0.1, 0.05);
  box.size_m = Eigen::Vector3d(0.04, 0.04, 0.10);
  job.object_box_W = box;
  job.object_box_id = grasp.object_id;
  job.place_W = TopDown({-0.3, -0.4, 0.06}, {1, 0, 0}).X_FG;  // the box's bottom 1 cm up
  const Result<PickPlan> ok = PlanPick(job, grasp, kHome, safety, GripperRange{0.01, 0.16, 3, 120});
  ASSERT_TRUE(ok.ok()) << ok.error().ToString();

  // The tool centre at 2 cm is above the 1 cm clearance, but the box held 5 cm
  // below it would go 3 cm into the table.
  job.place_W = TopDown({-0.3, -0.4, 0.02}, {1, 0, 0}).X_FG;
  const Result<PickPlan> sunk =
      PlanPick(job, grasp, kHome, safety, GripperRange{0.01, 0.16, 3, 120});
  ASSERT_FALSE(sunk.ok()) << "the held object was planned 3 cm into the table";
  EXPECT_EQ(sunk.error().field.rfind("place_down[", 0), 0u) << sunk.error().ToString();
  EXPECT_NE(sunk.error().message.find("held object"), std::string::npos);

  // Another object's box does not apply to this grasp.
  job.object_box_id = grasp.object_id + 1;
  EXPECT_TRUE(PlanPick(job, grasp, kHome, safety, GripperRange{0.01, 0.16, 3, 120}).ok());
}

}  // namespace
}  // namespace graspd
