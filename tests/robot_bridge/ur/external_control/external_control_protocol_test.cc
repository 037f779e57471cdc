#include "robot_bridge/ur/external_control/external_control_protocol.h"

#include <gtest/gtest.h>

#include <cmath>

namespace graspd::ur {
namespace {

TEST(ExternalControlProtocol, ReverseMessageIsEightBigEndianInt32s) {
  const auto bytes = EncodeReverseMessage(MakeTrajectoryControl(TrajectoryAction::kStart, 7, 100));
  ASSERT_EQ(bytes.size(), 32u);
  EXPECT_EQ(GetInt32(bytes.data()), 100);     // read timeout, ms
  EXPECT_EQ(GetInt32(bytes.data() + 4), 1);   // TRAJECTORY_START
  EXPECT_EQ(GetInt32(bytes.data() + 8), 7);   // point count
  EXPECT_EQ(GetInt32(bytes.data() + 28), 3);  // MODE_FORWARD
  EXPECT_EQ(bytes[3], 100);                   // big-endian
  const ReverseMessage back = DecodeReverseMessage(bytes);
  EXPECT_EQ(back.mode, ControlMode::kForward);
  EXPECT_EQ(TrajectoryActionOf(back), TrajectoryAction::kStart);
  EXPECT_EQ(TrajectoryPointCountOf(back), 7);
  const auto stopped = EncodeReverseMessage(MakeModeMessage(ControlMode::kStopped, 100));
  EXPECT_EQ(GetInt32(stopped.data() + 28), -2);
}

TEST(ExternalControlProtocol, TrajectoryPointsRoundTrip) {
  JointTrajectory trajectory(2);
  trajectory[0].q = {0.1, -1.5, 1.5, -1.5, -1.5, 0.25};
  trajectory[0].time_from_start_s = 0.5;
  trajectory[1].q = {0.2, -1.4, 1.4, -1.4, -1.4, 0.3};
  trajectory[1].qd = {0.1, 0, 0, 0, 0, 0};
  trajectory[1].time_from_start_s = 1.25;
  auto bytes = EncodeTrajectory(trajectory);
  ASSERT_TRUE(bytes.ok());
  ASSERT_EQ(bytes->size(), 2 * kTrajectoryPointBytes);
  EXPECT_EQ(GetInt32(bytes->data()), 100000);                          // 0.1 rad × 1e6
  EXPECT_EQ(GetInt32(bytes->data() + 72), 0);                          // JOINT (no velocities)
  EXPECT_EQ(GetInt32(bytes->data() + 76), 500000);                     // 0.5 s segment × 1e6
  EXPECT_EQ(GetInt32(bytes->data() + kTrajectoryPointBytes + 72), 2);  // JOINT_SPLINE
  double t = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    auto point =
        DecodeTrajectoryPoint(std::span<const std::uint8_t, kTrajectoryPointBytes>(
                                  bytes->data() + i * kTrajectoryPointBytes, kTrajectoryPointBytes),
                              &t);
    ASSERT_TRUE(point.ok());
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(point->q[j], trajectory[i].q[j], 1e-6);
      EXPECT_NEAR(point->qd[j], trajectory[i].qd[j], 1e-6);
    }
    EXPECT_NEAR(point->time_from_start_s, trajectory[i].time_from_start_s, 1e-6);
  }
}

TEST(ExternalControlProtocol, UnencodableTrajectoriesAreRefused) {
  EXPECT_EQ(EncodeTrajectory({}).error().field, "trajectory");
  JointTrajectory nan(1);
  nan[0].q[3] = std::nan("");
  nan[0].time_from_start_s = 1;
  EXPECT_EQ(EncodeTrajectory(nan).error().field, "points[0].q[3]");
  JointTrajectory backwards(2);
  backwards[0].time_from_start_s = 1;
  backwards[1].time_from_start_s = 1;
  EXPECT_EQ(EncodeTrajectory(backwards).error().field, "points[1].time_from_start_s");
  JointTrajectory huge(1);
  huge[0].q[0] = 5000;  // × 1e6 does not fit an int32
  huge[0].time_from_start_s = 1;
  EXPECT_EQ(EncodeTrajectory(huge).error().code, ErrorCode::kInvalidArgument);
}

// Finding 4: the control program runs a point without a duration as a bare
// movej at the controller's default speed; no such point may go out.
TEST(ExternalControlProtocol, APointWithoutADurationIsRefused) {
  JointTrajectory untimed(2);
  untimed[1].time_from_start_s = 0.5;  // point 0 at t = 0
  auto bytes = EncodeTrajectory(untimed);
  ASSERT_FALSE(bytes.ok()) << "point 0 with t = 0 was encoded";
  EXPECT_EQ(bytes.error().field, "points[0].time_from_start_s");
}

TEST(ExternalControlProtocol, ScriptCommandCarriesScaledValues) {
  const std::array<double, 4> payload{1.5, 0.0, 0.01, 0.05};
  const auto bytes = EncodeScriptCommand(ScriptCommand::kSetPayload, payload);
  ASSERT_EQ(bytes.size(), 112u);
  const DecodedScriptCommand decoded = DecodeScriptCommand(bytes);
  EXPECT_EQ(decoded.command, 1);
  EXPECT_DOUBLE_EQ(decoded.values[0], 1.5);
  EXPECT_DOUBLE_EQ(decoded.values[3], 0.05);
}

}  // namespace
}  // namespace graspd::ur
