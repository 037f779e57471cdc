// graspd + graspd-bridge + simulated UR5 controllers + simulated OnRobot RG6
// grippers, all over real loopback sockets (docs/architecture.md, robot_bridge/).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "proto/convert/pose_conversion.h"
#include "robot_bridge/bridge/pick_job_runner.h"
#include "robot_bridge/motion/motion_limits.h"
#include "robot_bridge/ur/rtde/rtde_client.h"
#include "tests/robot_bridge/bridge/cell_fixture.h"
#include "tests/support/wait_for.h"

namespace graspd::bridge::testing {
namespace {

using graspd::testing::WaitFor;
using namespace std::chrono_literals;

std::vector<v1::PickStage> Stages(const std::vector<v1::PickResponse>& progress) {
  std::vector<v1::PickStage> stages;
  for (const auto& p : progress) stages.push_back(p.stage());
  return stages;
}

std::string Describe(const std::vector<v1::PickResponse>& progress) {
  std::string text;
  for (const auto& p : progress) {
    text += v1::PickStage_Name(p.stage()) + " [" + p.arm() + "] " + p.message() + "\n";
  }
  return text;
}

// Records the joints an RTDE client sees while it runs.
class RtdeRecorder {
 public:
  explicit RtdeRecorder(std::uint16_t port) {
    ur::RtdeClientConfig config;
    config.port = port;
    auto client = ur::RtdeClient::Connect(config);
    EXPECT_TRUE(client.ok()) << (client.ok() ? "" : client.error().ToString());
    client_ = std::move(client).value();
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        Result<ur::UrState> state = client_->Receive(200ms);
        if (!state.ok()) continue;
        std::lock_guard lock(mu_);
        samples_.push_back(state->actual_q);
      }
    });
  }
  ~RtdeRecorder() {
    stop_ = true;
    thread_.join();
  }
  std::vector<JointVector> samples() {
    std::lock_guard lock(mu_);
    return samples_;
  }

 private:
  std::unique_ptr<ur::RtdeClient> client_;
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::vector<JointVector> samples_;
  std::thread thread_;
};

// Smallest distance from the tool centre (FK of the recorded joints) to p_W.
double ClosestToolApproach(const std::vector<JointVector>& samples, const BridgeArm& arm,
                           const Eigen::Vector3d& p_W) {
  double best = 1e9;
  for (const JointVector& q : samples) {
    best = std::min(best, (ToolPoseInWorld(arm.safety, q).translation() - p_W).norm());
  }
  return best;
}

std::size_t MovingArm(SimulatedCell& cell) {
  for (std::size_t i = 0; i < cell.cell().arms.size(); ++i) {
    if (cell.ur(i).arm().Moving()) return i;
  }
  return cell.cell().arms.size();
}

TEST(PickEndToEndTest, PickMovesTheArmThroughGraspAndLiftAndThePlaceIsReached) {
  SimulatedCell cell;
  ASSERT_TRUE(cell.WaitAttached());
  RtdeRecorder left(cell.ur(0).rtde_port()), right(cell.ur(1).rtde_port());
  Pose place = Pose::Identity();
  place.translation() = Eigen::Vector3d(0.0, 0.25, 0.08);
  place.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<v1::PickResponse> progress;
  const grpc::Status status = cell.Pick(&progress, 1.0, place);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_PLACED) << Describe(progress);
  const std::vector<v1::PickStage> stages = Stages(progress);
  for (v1::PickStage stage :
       {v1::PICK_STAGE_PLANNED, v1::PICK_STAGE_ACCEPTED, v1::PICK_STAGE_MOVING,
        v1::PICK_STAGE_GRASPED, v1::PICK_STAGE_LIFTED}) {
    EXPECT_NE(std::find(stages.begin(), stages.end(), stage), stages.end())
        << v1::PickStage_Name(stage) << " missing:\n"
        << Describe(progress);
  }
  // The gripper closed on the 5 cm object and felt it.
  const auto grasped = std::find_if(progress.begin(), progress.end(), [](const auto& p) {
    return p.stage() == v1::PICK_STAGE_GRASPED;
  });
  ASSERT_NE(grasped, progress.end());
  EXPECT_TRUE(grasped->grip_detected());
  EXPECT_NEAR(grasped->gripper_width_m(), 0.05, 0.003);
  // The joints seen over RTDE took the tool to the grasp and to the place pose.
  const std::string arm_name = grasped->arm();
  const std::size_t i = arm_name == "left" ? 0 : 1;
  const BridgeArm& arm = *cell.bridge().arms()[i];
  Result<Pose> X_WG = FromProtoPose(grasped->grasp().pose(), "grasp");
  ASSERT_TRUE(X_WG.ok());
  const std::vector<JointVector> samples = (i == 0 ? left : right).samples();
  ASSERT_GT(samples.size(), 50u);
  EXPECT_LT(ClosestToolApproach(samples, arm, X_WG->translation()), 0.01);
  EXPECT_LT(ClosestToolApproach(samples, arm, place.translation()), 0.01);
  EXPECT_GT(cell.ur(i).motion_commands_received(), 0u);
  // The bridge counts the job after it has written the last progress (which may reach us first).
  WaitFor([&] { return cell.bridge().status().jobs_succeeded != 0; }, 2s);
  EXPECT_EQ(cell.bridge().status().jobs_succeeded, 1);
}

TEST(PickEndToEndTest, TheSecondArmPicksWhenTheClosestCannotReach) {
  // Left's hand starts closest to the objects, but its base is 1.3 m away
  // (beyond a UR5's reach); right's hand starts at the far edge.
  std::vector<SimArmSpec> arms(2);
  arms[0].name = "left";
  arms[0].X_WBase.translation() = Eigen::Vector3d(-1.3, 0.0, 0.0);
  arms[0].X_WBase.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  arms[0].initial_q = {0.0, -0.4, 0.2, -1.37, -1.5708, 0.0};
  arms[1].name = "right";
  arms[1].X_WBase.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  arms[1].initial_q = {3.1416, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  SimulatedCell cell(arms);
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  ASSERT_TRUE(cell.Pick(&progress).ok());
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_LIFTED) << Describe(progress);
  for (const auto& p : progress) {
    if (p.stage() == v1::PICK_STAGE_ACCEPTED) {
      EXPECT_EQ(p.arm(), "right");
    }
  }
  EXPECT_EQ(cell.ur(0).motion_commands_received(), 0u);
  EXPECT_GT(cell.ur(1).motion_commands_received(), 0u);
}

TEST(PickEndToEndTest, StoppingGraspdMidJobHoldsTheArmAndTheBridgeReportsIt) {
  SimulatedCell cell;
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  std::thread pick([&] { (void)cell.Pick(&progress, 0.3); });
  ASSERT_TRUE(WaitFor([&] { return MovingArm(cell) < 2; }, 30s));
  const std::size_t moving = MovingArm(cell);
  cell.StopServer();
  pick.join();
  // Stopped within the watchdog period (100 ms) plus the stop's own ramp.
  EXPECT_TRUE(WaitFor([&] { return !cell.ur(moving).arm().Moving(); }, 500ms));
  const JointVector q1 = cell.ur(moving).arm().Snapshot().actual_q;
  std::this_thread::sleep_for(200ms);
  const JointVector q2 = cell.ur(moving).arm().Snapshot().actual_q;
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(q1[j], q2[j], 1e-6);
  EXPECT_TRUE(WaitFor([&] { return cell.bridge().status().holds >= 1; }, 2s));
  EXPECT_EQ(cell.bridge().status().jobs_succeeded, 0);
}

TEST(PickEndToEndTest, AProtectiveStopFailsTheJobWithThatReason) {
  SimulatedCell cell;
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  std::thread pick([&] { EXPECT_TRUE(cell.Pick(&progress, 0.3).ok()); });
  ASSERT_TRUE(WaitFor([&] { return MovingArm(cell) < 2; }, 30s));
  cell.ur(MovingArm(cell)).TriggerProtectiveStop();
  pick.join();
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_FAILED);
  EXPECT_NE(progress.back().message().find("protective stop"), std::string::npos)
      << Describe(progress);
}

TEST(PickEndToEndTest, ADroppedControllerConnectionFailsTheJobAndTheBridgeReconnects) {
  SimulatedCell cell;
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  std::thread pick([&] { EXPECT_TRUE(cell.Pick(&progress, 0.3).ok()); });
  ASSERT_TRUE(WaitFor([&] { return MovingArm(cell) < 2; }, 30s));
  cell.ur(MovingArm(cell)).DropConnections();
  pick.join();
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_FAILED) << Describe(progress);
  // The next pick reconnects and succeeds.
  std::vector<v1::PickResponse> again;
  ASSERT_TRUE(cell.Pick(&again).ok());
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(again.back().stage(), v1::PICK_STAGE_LIFTED) << Describe(again);
}

TEST(PickEndToEndTest, UnsafeRequestsAreRefusedBeforeAnyByteReachesTheController) {
  // A workspace box that excludes the table: no grasp can be reached safely.
  SimulatedCell cell(FacingArms(), [](CellConfig& c) {
    for (ArmCellConfig& arm : c.arms) arm.workspace_W = {{1.2, -1.0, -0.05}, {1.5, 1.0, 1.0}};
  });
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  ASSERT_TRUE(cell.Pick(&progress).ok());
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_FAILED) << Describe(progress);
  // A speed above the caps is refused by graspd itself.
  std::vector<v1::PickResponse> fast;
  EXPECT_EQ(cell.Pick(&fast, 1.5).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  // A job with a NaN grasp is refused by the bridge.
  v1::PickJob nan_job;
  nan_job.set_job_id("nan");
  nan_job.add_grasps()->mutable_pose()->mutable_position()->set_x(std::nan(""));
  std::vector<BridgeArm*> arms;
  for (const auto& a : cell.bridge().arms()) arms.push_back(a.get());
  std::vector<v1::JobProgress> reports;
  std::atomic<bool> stop{false};
  RunPickJob(
      nan_job, arms, cell.cell(), [&](const v1::JobProgress& p) { reports.push_back(p); }, stop);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].stage(), v1::PICK_STAGE_FAILED);
  EXPECT_NE(reports[0].message().find("job.grasps[0].pose"), std::string::npos);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(cell.ur(i).motion_commands_received(), 0u);
}

}  // namespace
}  // namespace graspd::bridge::testing
