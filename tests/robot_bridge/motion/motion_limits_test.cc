#include "robot_bridge/motion/motion_limits.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace graspd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// UR home with the wrist down: with a 0.2 m tool the tool centre is at about
// (-0.487, -0.109, 0.232) pointing down.
const JointVector kHome{0, -1.5708, 1.5708, -1.5708, -1.5708, 0};

ArmSafetyConfig TestConfig() {
  ArmSafetyConfig config;
  config.workspace_W.min_m = Eigen::Vector3d(-1.0, -1.0, -0.05);
  config.workspace_W.max_m = Eigen::Vector3d(1.0, 1.0, 1.2);
  config.table_height_W_m = 0.0;
  config.X_FT.translation() = Eigen::Vector3d(0, 0, 0.2);
  config.cell_caps = {1.0, 8.0, 0.5};
  return config;
}

JointTrajectoryPoint At(const JointVector& q, double t) {
  JointTrajectoryPoint p;
  p.q = q;
  p.time_from_start_s = t;
  return p;
}

// Joint 3 (index 2) from home by `delta` over `duration`, at rest at both ends.
JointTrajectory ElbowMove(double delta, double duration, int steps = 10) {
  JointTrajectory t;
  for (int k = 0; k <= steps; ++k) {
    JointVector q = kHome;
    const double u = static_cast<double>(k) / steps;
    q[2] += delta * (3 * u * u - 2 * u * u * u);  // smooth step
    t.push_back(At(q, u * duration));
  }
  return t;
}

MaybeError Check(const JointTrajectory& t, const ArmSafetyConfig& config = TestConfig()) {
  return CheckTrajectory(t, config, EffectiveCaps(config));
}

TEST(MotionLimitsTest, ASlowSmoothMoveInsideTheCellPasses) {
  EXPECT_EQ(Check(ElbowMove(0.3, 2.0)), std::nullopt);
  EXPECT_EQ(CheckTrajectory(ElbowMove(0.3, 2.0), TestConfig(), EffectiveCaps(TestConfig()), kHome),
            std::nullopt);
}

TEST(MotionLimitsTest, NonFinitePosesAndBadRotationsAreRefused) {
  Pose X = Pose::Identity();
  EXPECT_EQ(CheckPose(X, "place_W"), std::nullopt);
  X.translation().y() = kNaN;
  MaybeError e = CheckPose(X, "place_W");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(e->field, "place_W");
  Pose sheared = Pose::Identity();
  sheared.linear()(0, 1) = 0.2;
  EXPECT_TRUE(CheckPose(sheared, "X").has_value());
  Pose mirrored = Pose::Identity();
  mirrored.linear()(2, 2) = -1;
  EXPECT_TRUE(CheckPose(mirrored, "X").has_value());
  EXPECT_EQ(CheckUnitQuaternion(Eigen::Quaterniond(0, 0, 0, 1), "q"), std::nullopt);
  EXPECT_EQ(CheckUnitQuaternion(Eigen::Quaterniond(1, 1, 0, 0), "q")->field, "q");
  EXPECT_TRUE(CheckUnitQuaternion(Eigen::Quaterniond(kNaN, 0, 0, 1), "q").has_value());

  JointTrajectory t = ElbowMove(0.3, 2.0);
  t[4].q[1] = kNaN;
  e = Check(t);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[4].q[1]");
}

TEST(MotionLimitsTest, ToolCentreOutsideTheWorkspaceIsRefused) {
  ArmSafetyConfig config = TestConfig();
  config.workspace_W.min_m.x() = -0.45;  // the tool centre at home is at x = -0.487
  const MaybeError e = Check(ElbowMove(0.3, 2.0), config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[0]");
  EXPECT_NE(e->message.find("outside the workspace box"), std::string::npos) << e->message;
}

TEST(MotionLimitsTest, ToolCentreBelowTheTableIsRefused) {
  ArmSafetyConfig config = TestConfig();
  // The tool centre sits at z = 0.232 at home; a table 5 mm below it is
  // inside the 10 mm clearance.
  config.table_height_W_m = ToolPoseInWorld(config, kHome).translation().z() - 0.005;
  const MaybeError e = Check(ElbowMove(0.3, 2.0), config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[0]");
  EXPECT_NE(e->message.find("below the table"), std::string::npos) << e->message;
}

TEST(MotionLimitsTest, LeavingTheWorkspaceBetweenWaypointsIsRefused) {
  // Base joint from -0.6 to 0.6 rad with the wrist down: both ends lie inside
  // x >= -0.58, the arc between them swings out to x = -0.61.
  ArmSafetyConfig config = TestConfig();
  config.workspace_W.min_m.x() = -0.58;
  JointVector a{-0.6, -1.2, 1.6, -1.97, -1.5708, 0}, b = a;
  b[0] = 0.6;
  JointTrajectory t{At(a, 0.0), At(b, 2.0)};
  const MaybeError e = Check(t, config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[1]");
  EXPECT_NE(e->message.find("between waypoints 0 and 1"), std::string::npos) << e->message;
  config.workspace_W.min_m.x() = -0.7;
  EXPECT_EQ(Check(t, config), std::nullopt);
}

TEST(MotionLimitsTest, JointSpeedOverTheCapIsRefused) {
  JointVector q = kHome;
  q[3] += 0.35;  // in 0.1 s: 3.5 rad/s
  const MaybeError e = Check({At(kHome, 0.0), At(q, 0.1)});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[1].qd[3]");
  EXPECT_NE(e->message.find("joint speed 3.500 rad/s"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("above the cap 1.000 rad/s"), std::string::npos) << e->message;

  JointTrajectory declared = ElbowMove(0.3, 2.0);
  declared[5].qd[0] = -1.5;
  const MaybeError d = Check(declared);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->field, "trajectory[5].qd[0]");
}

TEST(MotionLimitsTest, JointAccelerationOverTheCapIsRefused) {
  // 0.3 rad in 0.4 s from rest: peak acceleration far above 8 rad/s^2 while
  // the speed (at most 1.13 rad/s with the smooth step) is a near miss; use
  // a cap of 2 rad/s for speed so only acceleration fails.
  ArmSafetyConfig config = TestConfig();
  config.cell_caps.max_joint_speed_rad_s = 2.0;
  config.cell_caps.max_tool_speed_m_s = 3.0;
  const MaybeError e = Check(ElbowMove(0.3, 0.4), config);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->message.find("joint acceleration"), std::string::npos) << e->message;
  EXPECT_NE(e->field.find(".q[2]"), std::string::npos) << e->field;
}

TEST(MotionLimitsTest, ToolSpeedOverTheCapIsRefused) {
  // The base joint at 0.9 rad/s swings the tool at ~0.45 m radius: ~0.45 m/s,
  // over a 0.3 m/s cell cap.
  ArmSafetyConfig config = TestConfig();
  config.cell_caps.max_tool_speed_m_s = 0.3;
  JointVector b = kHome;
  b[0] += 0.09;
  const MaybeError e = Check({At(kHome, 0.0), At(b, 0.1)}, config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[1]");
  EXPECT_NE(e->message.find("tool speed"), std::string::npos) << e->message;
}

TEST(MotionLimitsTest, CellCapsTighterThanTheHardCapsApply) {
  ArmSafetyConfig config = TestConfig();
  EXPECT_EQ(CheckArmSafetyConfig(config), std::nullopt);
  const MotionCaps caps = EffectiveCaps(config);
  EXPECT_EQ(caps.max_joint_speed_rad_s, 1.0);
  EXPECT_EQ(caps.max_joint_accel_rad_s2, 8.0);
  EXPECT_EQ(caps.max_tool_speed_m_s, 0.5);
  // 2.5 rad/s is within the UR's 3.14 rad/s but above this cell's 1 rad/s.
  JointVector q = kHome;
  q[4] += 0.25;
  const MaybeError e = Check({At(kHome, 0.0), At(q, 0.1)}, config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[1].qd[4]");
  EXPECT_EQ(
      CheckTrajectory({At(kHome, 0.0), At(q, 0.1)}, config, kUrHardCaps).value_or(Error{}).field,
      "trajectory[0].q[4]");  // hard caps: the speed passes, 50 rad/s^2 from rest does not

  config.cell_caps.max_joint_speed_rad_s = 4.0;  // above the UR's 3.14
  const MaybeError too_fast = CheckArmSafetyConfig(config);
  ASSERT_TRUE(too_fast.has_value());
  EXPECT_EQ(too_fast->field, "cell_caps.max_joint_speed_rad_s");
  EXPECT_NE(too_fast->message.find("above the hard limit"), std::string::npos);
  config.cell_caps.max_joint_speed_rad_s = 1.0;
  config.cell_caps.max_tool_speed_m_s = 0.0;
  EXPECT_EQ(CheckArmSafetyConfig(config)->field, "cell_caps.max_tool_speed_m_s");
}

TEST(MotionLimitsTest, BadConfigurationsAreRefusedAtConfigTime) {
  ArmSafetyConfig config = TestConfig();
  config.workspace_W.max_m.z() = -0.1;
  EXPECT_EQ(CheckArmSafetyConfig(config)->field, "workspace_W");
  config = TestConfig();
  config.joint_limits.min_q[3] = 1.0;
  config.joint_limits.max_q[3] = 1.0;
  EXPECT_EQ(CheckArmSafetyConfig(config)->field, "joint_limits[3]");
  config = TestConfig();
  config.X_FT.translation().z() = kNaN;
  EXPECT_EQ(CheckArmSafetyConfig(config)->field, "X_FT");
  config = TestConfig();
  config.table_clearance_m = -0.01;
  EXPECT_EQ(CheckArmSafetyConfig(config)->field, "table_clearance_m");
}

TEST(MotionLimitsTest, NonIncreasingTimesAreRefused) {
  JointTrajectory t = ElbowMove(0.3, 2.0);
  t[3].time_from_start_s = t[2].time_from_start_s;
  MaybeError e = Check(t);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[3].time_from_start_s");
  t = ElbowMove(0.3, 2.0);
  t[0].time_from_start_s = -0.1;
  EXPECT_EQ(Check(t)->field, "trajectory[0].time_from_start_s");
  EXPECT_EQ(Check({})->field, "trajectory");
}

TEST(MotionLimitsTest, JointLimitsAndTheStartingJointsAreEnforced) {
  ArmSafetyConfig config = TestConfig();
  config.joint_limits.max_q[2] = 1.7;  // the move ends at 1.87
  MaybeError e = Check(ElbowMove(0.3, 2.0), config);
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->field.find(".q[2]"), std::string::npos);
  EXPECT_NE(e->message.find("outside its limits"), std::string::npos);

  JointVector elsewhere = kHome;
  elsewhere[0] += 0.2;
  e = CheckTrajectory(ElbowMove(0.3, 2.0), TestConfig(), EffectiveCaps(TestConfig()), elsewhere);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "trajectory[0].q[0]");
}

TEST(MotionLimitsTest, SpeedRequestsAboveTheCapsAreRefused) {
  EXPECT_EQ(CheckSpeedRequest(1.0), std::nullopt);
  EXPECT_EQ(CheckSpeedRequest(0.25), std::nullopt);
  for (double bad : {0.0, -0.5, 1.5, kNaN, std::numeric_limits<double>::infinity()}) {
    const MaybeError e = CheckSpeedRequest(bad);
    ASSERT_TRUE(e.has_value()) << bad;
    EXPECT_EQ(e->field, "speed_scale");
  }
  EXPECT_NE(CheckSpeedRequest(1.5)->message.find("more than the caps allow"), std::string::npos);
}

// Finding 12: the gripper's parts and a held object, not only the tool
// centre, must stay inside the workspace and above the table.
TEST(CheckTrajectoryTest, ToolPartsAreCheckedLikeTheToolCentre) {
  ArmSafetyConfig config = TestConfig();
  const Pose X_WT = ToolPoseInWorld(config, kHome);
  // The table just below the tool centre's clearance: the centre passes.
  config.table_height_W_m = X_WT.translation().z() - config.table_clearance_m - 0.001;
  const JointTrajectory still = {At(kHome, 0), At(kHome, 0.1)};
  ASSERT_EQ(CheckTrajectory(still, config, EffectiveCaps(config), kHome), std::nullopt);

  // A finger whose corner hangs 5 cm below the tool centre (in W).
  ToolPart finger;
  finger.name = "finger";
  finger.X_TP.translation() = X_WT.linear().transpose() * Eigen::Vector3d(0, 0, -0.05);
  config.tool_parts = {finger};
  MaybeError low = CheckTrajectory(still, config, EffectiveCaps(config), kHome);
  ASSERT_TRUE(low.has_value()) << "a finger 5 cm below the table's clearance passed";
  EXPECT_EQ(low->field, "trajectory[0]");
  EXPECT_NE(low->message.find("finger corner at z ="), std::string::npos) << low->message;
  EXPECT_NE(low->message.find("below the table"), std::string::npos) << low->message;

  // A gripper body poking out of the workspace box sideways.
  config = TestConfig();
  ToolPart body;
  body.name = "gripper body";
  body.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  body.X_TP.translation() =
      X_WT.linear().transpose() * (Eigen::Vector3d(config.workspace_W.min_m.x() + 0.02, 0, 0) -
                                   Eigen::Vector3d(X_WT.translation().x(), 0, 0));
  config.tool_parts = {body};
  MaybeError outside = CheckTrajectory(still, config, EffectiveCaps(config), kHome);
  ASSERT_TRUE(outside.has_value());
  EXPECT_NE(outside->message.find("gripper body corner"), std::string::npos) << outside->message;
  EXPECT_NE(outside->message.find("outside the workspace box"), std::string::npos);
}

TEST(CheckTrajectoryTest, AHeldObjectMayRestOnTheTableButNotSinkIntoIt) {
  ArmSafetyConfig config = TestConfig();
  const Pose X_WT = ToolPoseInWorld(config, kHome);
  const JointTrajectory still = {At(kHome, 0), At(kHome, 0.1)};
  ToolPart object;
  object.name = "held object";
  object.rests_on_table = true;
  object.size_m = Eigen::Vector3d(0.04, 0.04, 0.1);
  auto with_bottom_at = [&](double z_W) {
    // Box centre straight below the tool centre, its bottom face at z_W.
    const Eigen::Vector3d centre_W(X_WT.translation().x(), X_WT.translation().y(), z_W + 0.05);
    object.X_TP = X_WT.inverse() * Eigen::Translation3d(centre_W) * Pose(X_WT.linear());
    config.tool_parts = {object};
    return CheckTrajectory(still, config, EffectiveCaps(config), kHome);
  };
  EXPECT_EQ(with_bottom_at(0.0), std::nullopt) << "resting on the table is allowed";
  EXPECT_EQ(with_bottom_at(-0.003), std::nullopt) << "within the resting tolerance";
  MaybeError sunk = with_bottom_at(-0.02);
  ASSERT_TRUE(sunk.has_value());
  EXPECT_NE(sunk->message.find("held object corner at z ="), std::string::npos) << sunk->message;
  EXPECT_NE(sunk->message.find("into the table"), std::string::npos) << sunk->message;
}

TEST(CheckArmSafetyConfigTest, CellJointLimitsMustLieWithinTheArmsOwn) {
  ArmSafetyConfig config = TestConfig();
  config.joint_limits.min_q[2] = -3.0;
  config.joint_limits.max_q[2] = 3.0;
  EXPECT_EQ(CheckArmSafetyConfig(config), std::nullopt);
  config.joint_limits.max_q[2] = 3.5;  // the UR5's elbow turns at most ±π
  MaybeError wide = CheckArmSafetyConfig(config);
  ASSERT_TRUE(wide.has_value());
  EXPECT_EQ(wide->field, "joint_limits[2]");
  // Cell limits apply to every waypoint.
  config = TestConfig();
  config.joint_limits.max_q[2] = kHome[2] + 0.05;
  MaybeError beyond = CheckTrajectory(ElbowMove(0.1, 1.0), config, EffectiveCaps(config), kHome);
  ASSERT_TRUE(beyond.has_value());
  EXPECT_NE(beyond->message.find("outside its limits"), std::string::npos);
}

}  // namespace
}  // namespace graspd
