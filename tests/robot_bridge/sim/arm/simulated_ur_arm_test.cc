#include "robot_bridge/sim/arm/simulated_ur_arm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;

SimulatedUrArmConfig Running() {
  SimulatedUrArmConfig config;
  config.initial_mode = RobotMode::kRunning;
  return config;
}

JointTrajectory OnePoint(const JointVector& q, double t) {
  JointTrajectory trajectory(1);
  trajectory[0].q = q;
  trajectory[0].time_from_start_s = t;
  return trajectory;
}

void WaitWhileMoving(SimulatedUrArm& arm) {
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (arm.Moving() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

TEST(SimulatedUrArm, ModeMachinePowerOnThenBrakeRelease) {
  SimulatedUrArm arm;
  std::string why;
  EXPECT_EQ(arm.Snapshot().robot_mode, RobotMode::kPowerOff);
  EXPECT_FALSE(arm.BrakeRelease(&why));
  EXPECT_NE(why.find("POWER_OFF"), std::string::npos);
  EXPECT_FALSE(arm.FollowTrajectory(OnePoint({}, 0.1), &why));
  ASSERT_TRUE(arm.PowerOn(&why));
  EXPECT_EQ(arm.Snapshot().robot_mode, RobotMode::kIdle);
  ASSERT_TRUE(arm.BrakeRelease(&why));
  EXPECT_EQ(arm.Snapshot().robot_mode, RobotMode::kRunning);
  arm.PowerOff();
  EXPECT_EQ(arm.Snapshot().robot_mode, RobotMode::kPowerOff);
}

TEST(SimulatedUrArm, FollowsWaypointsToTheLast) {
  SimulatedUrArm arm(Running());
  JointTrajectory trajectory(2);
  trajectory[0].q = {0.1, -1.5, 1.5, -1.5, -1.5, 0.1};
  trajectory[0].time_from_start_s = 0.05;
  trajectory[1].q = {0.2, -1.4, 1.4, -1.4, -1.4, 0.2};
  trajectory[1].time_from_start_s = 0.1;
  std::string why;
  ASSERT_TRUE(arm.FollowTrajectory(trajectory, &why)) << why;
  EXPECT_TRUE(arm.Moving());
  WaitWhileMoving(arm);
  EXPECT_TRUE(arm.LastTrajectorySucceeded());
  const UrState state = arm.Snapshot();
  EXPECT_EQ(state.actual_q, trajectory[1].q);
  EXPECT_EQ(state.actual_qd, JointVector{});
}

TEST(SimulatedUrArm, JointSpeedIsClampedToTheDrivesLimit) {
  SimulatedUrArmConfig config = Running();
  config.max_joint_speed_rad_s = 1.0;
  SimulatedUrArm arm(config);
  const JointVector start = arm.Snapshot().actual_q;
  JointVector far = start;
  far[0] += 3.0;  // asked to arrive almost at once
  std::string why;
  const auto t0 = Clock::now();
  ASSERT_TRUE(arm.FollowTrajectory(OnePoint(far, 0.001), &why));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double moved = arm.Snapshot().actual_q[0] - start[0];
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GT(moved, 0.0);
  EXPECT_LE(moved, 1.0 * elapsed_s + 1e-9);  // never faster than the limit
  EXPECT_TRUE(arm.Moving());
}

TEST(SimulatedUrArm, ProtectiveStopHaltsAndRefusesMotionUntilUnlocked) {
  SimulatedUrArm arm(Running());
  JointVector target = arm.Snapshot().actual_q;
  target[1] += 1.0;
  std::string why;
  ASSERT_TRUE(arm.FollowTrajectory(OnePoint(target, 2.0), &why));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  arm.TriggerProtectiveStop();
  EXPECT_FALSE(arm.Moving());
  EXPECT_FALSE(arm.LastTrajectorySucceeded());
  const JointVector stopped_at = arm.Snapshot().actual_q;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(arm.Snapshot().actual_q, stopped_at);
  EXPECT_EQ(arm.Snapshot().safety_mode, SafetyMode::kProtectiveStop);
  EXPECT_FALSE(arm.FollowTrajectory(OnePoint(target, 1.0), &why));
  EXPECT_NE(why.find("PROTECTIVE_STOP"), std::string::npos);
  ASSERT_TRUE(arm.UnlockProtectiveStop(&why));
  EXPECT_EQ(arm.Snapshot().safety_mode, SafetyMode::kNormal);
  EXPECT_TRUE(arm.FollowTrajectory(OnePoint(target, 0.01), &why));
}

TEST(SimulatedUrArm, LeavingTheJointRangeIsAProtectiveStop) {
  SimulatedUrArm arm(Running());
  JointVector target = arm.Snapshot().actual_q;
  target[2] = 3.5;  // the elbow's range is ±π
  std::string why;
  ASSERT_TRUE(arm.FollowTrajectory(OnePoint(target, 0.01), &why));
  WaitWhileMoving(arm);
  const UrState state = arm.Snapshot();
  EXPECT_EQ(state.safety_mode, SafetyMode::kProtectiveStop);
  EXPECT_LE(state.actual_q[2], 3.1416);
  EXPECT_FALSE(arm.LastTrajectorySucceeded());
}

TEST(SimulatedUrArm, StopMotionStopsNow) {
  SimulatedUrArm arm(Running());
  JointVector target = arm.Snapshot().actual_q;
  target[0] += 1.0;
  std::string why;
  ASSERT_TRUE(arm.FollowTrajectory(OnePoint(target, 1.0), &why));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  arm.StopMotion();
  EXPECT_FALSE(arm.Moving());
  EXPECT_FALSE(arm.LastTrajectorySucceeded());
  EXPECT_LT(arm.Snapshot().actual_q[0], target[0]);
}

}  // namespace
}  // namespace graspd::ur

namespace graspd::ur {
namespace {

TEST(SimulatedUrArm, TcpPoseIsTheFlangeByForwardKinematics) {
  SimulatedUrArmConfig config;
  config.initial_q = {0.3, -1.2, 1.1, -1.4, -1.5, 0.2};
  SimulatedUrArm arm(config);
  const UrState state = arm.Snapshot();
  const Pose X_BF = UrForwardKinematics(config.initial_q);
  EXPECT_NEAR(state.actual_TCP_pose[0], X_BF.translation().x(), 1e-12);
  EXPECT_NEAR(state.actual_TCP_pose[1], X_BF.translation().y(), 1e-12);
  EXPECT_NEAR(state.actual_TCP_pose[2], X_BF.translation().z(), 1e-12);
  const Eigen::Vector3d r(state.actual_TCP_pose[3], state.actual_TCP_pose[4],
                          state.actual_TCP_pose[5]);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  EXPECT_TRUE(R.isApprox(X_BF.rotation(), 1e-9));
}

}  // namespace
}  // namespace graspd::ur
