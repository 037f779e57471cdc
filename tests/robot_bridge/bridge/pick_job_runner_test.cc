// RunPickJob on real bridge arms against the simulated UR controllers and
// OnRobot RG6 grippers over loopback (every port ephemeral): which arms are
// readied, and what readying may do (docs/operations.md, cell key
// arms[].auto_enable).
#include "robot_bridge/bridge/pick_job_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "proto/convert/pose_conversion.h"
#include "robot_bridge/sim/controller/ur_controller_sim.h"
#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"

namespace graspd::bridge {
namespace {

struct SimArm {
  std::unique_ptr<ur::UrControllerSim> ur;
  std::unique_ptr<OnRobotRgSim> gripper;
};

// Arms as in tests/robot_bridge/bridge/cell_fixture.cc: left at x = -0.5
// facing +x, right at x = +0.5; both hands start above the table centre.
class RunnerCell {
 public:
  // `arm_yaml` is added to every arm's entry (e.g. "    auto_enable: true\n").
  explicit RunnerCell(const std::string& arm_yaml, std::size_t arm_count = 2) {
    const char* names[] = {"left", "right"};
    const char* bases[] = {"{position: [-0.5, 0.0, 0.0], rpy_deg: [0, 0, 180]}",
                           "{position: [0.5, 0.0, 0.0], rpy_deg: [0, 0, 0]}"};
    std::string yaml = "robot_name: cell-1\ntable_height_m: 0.0\narms:\n";
    for (std::size_t i = 0; i < arm_count; ++i) {
      ur::UrControllerSimConfig sim;
      sim.rtde_port = sim.primary_port = sim.secondary_port = sim.dashboard_port = 0;
      auto ur = ur::UrControllerSim::Start(sim);
      EXPECT_TRUE(ur.ok());
      if (!ur.ok()) return;
      OnRobotRgSimConfig rg;
      rg.port = 0;
      rg.object_width_m = 0.05;
      auto gripper = OnRobotRgSim::Start(rg);
      EXPECT_TRUE(gripper.ok());
      if (!gripper.ok()) return;
      yaml +=
          std::string("  - name: ") + names[i] + "\n    base: " + bases[i] +
          "\n    controller: {host: 127.0.0.1, rtde_port: " + std::to_string((*ur)->rtde_port()) +
          ", dashboard_port: " + std::to_string((*ur)->dashboard_port()) +
          ", script_port: " + std::to_string((*ur)->secondary_port()) +
          "}\n    external_control: {reverse_port: 0, trajectory_port: 0, "
          "script_command_port: 0, watchdog_ms: 500}\n"
          "    gripper: {type: onrobot_rg6, host: 127.0.0.1, port: " +
          std::to_string((*gripper)->port()) +
          ", tcp_offset_m: 0.20}\n"
          "    workspace: {min: [-1.5, -1.0, -0.05], max: [1.5, 1.0, 1.0]}\n"
          "    caps: {max_joint_speed_rad_s: 3.0, max_joint_accel_rad_s2: 30.0, "
          "max_tool_speed_m_s: 2.0}\n" +
          arm_yaml;
      sims.push_back({std::move(ur).value(), std::move(gripper).value()});
    }
    Result<CellConfig> parsed = ParseCellConfig(yaml);
    EXPECT_TRUE(parsed.ok()) << parsed.error().ToString();
    if (!parsed.ok()) return;
    cell = *parsed;
    for (const ArmCellConfig& arm : cell.arms) {
      auto made = MakeUrBridgeArm(arm, cell);
      EXPECT_TRUE(made.ok()) << made.error().ToString();
      if (!made.ok()) return;
      arms.push_back(std::move(made).value());
    }
  }
  bool ok() const { return !arms.empty() && arms.size() == sims.size(); }

  std::vector<v1::JobProgress> Run(const v1::PickJob& job, const std::atomic<bool>& stop) {
    std::vector<BridgeArm*> raw;
    for (auto& a : arms) raw.push_back(a.get());
    std::vector<v1::JobProgress> reports;
    RunPickJob(
        job, raw, cell, [&](const v1::JobProgress& p) { reports.push_back(p); }, stop);
    return reports;
  }
  ur::RobotMode Mode(std::size_t i) { return sims[i].ur->arm().Snapshot().robot_mode; }

  std::vector<SimArm> sims;  // first: the bridge arms below talk to them
  CellConfig cell;
  std::vector<std::unique_ptr<BridgeArm>> arms;
};

// A top-down grasp of the 5 cm object at (-0.25, 0.1, 0.05): in front of the
// left arm, whose hand is a little closer to it.
v1::PickJob TopDownJob() {
  Pose X_WG = Pose::Identity();
  X_WG.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_WG.translation() = Eigen::Vector3d(-0.25, 0.1, 0.05);
  v1::PickJob job;
  job.set_job_id("job-1");
  v1::Grasp& grasp = *job.add_grasps();
  ToProtoPose(X_WG, *grasp.mutable_pose());
  grasp.set_opening_m(0.08);
  grasp.set_force_n(40);
  job.set_speed_scale(1.0);
  return job;
}

std::string Describe(const std::vector<v1::JobProgress>& reports) {
  std::string text;
  for (const auto& p : reports) {
    text += v1::PickStage_Name(p.stage()) + " [" + p.arm() + "] " + p.message() + "\n";
  }
  return text;
}

TEST(RunPickJobTest, ByDefaultAnArmThatIsNotRunningFailsTheJobAndStaysPoweredOff) {
  RunnerCell cell("");
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  const std::vector<v1::JobProgress> reports = cell.Run(TopDownJob(), stop);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage(), v1::PICK_STAGE_FAILED) << Describe(reports);
  EXPECT_NE(reports.back().message().find("not RUNNING (robot mode POWER_OFF)"), std::string::npos)
      << Describe(reports);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(cell.Mode(i), ur::RobotMode::kPowerOff) << "arm " << i << " was powered on";
    EXPECT_EQ(cell.sims[i].ur->scripts_received(), 0u);
  }
}

TEST(RunPickJobTest, WithAutoEnableOnlyTheChosenArmIsPoweredOn) {
  RunnerCell cell("    auto_enable: true\n");
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  const std::vector<v1::JobProgress> reports = cell.Run(TopDownJob(), stop);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage(), v1::PICK_STAGE_LIFTED) << Describe(reports);
  EXPECT_EQ(reports.back().arm(), "left") << Describe(reports);
  EXPECT_EQ(cell.Mode(0), ur::RobotMode::kRunning);
  EXPECT_EQ(cell.Mode(1), ur::RobotMode::kPowerOff) << "the arm that was not chosen was powered on";
  EXPECT_EQ(cell.sims[1].ur->scripts_received(), 0u);
}

TEST(RunPickJobTest, AStopWhileReadyingLeavesTheBrakesApplied) {
  RunnerCell cell("    auto_enable: true\n", 1);
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  // An emergency stop arrives just after the arm powered on, before the brake release.
  cell.sims[0].ur->arm().SetModeChangeHook([&](ur::RobotMode mode) {
    if (mode == ur::RobotMode::kIdle) stop.store(true);
  });
  const std::vector<v1::JobProgress> reports = cell.Run(TopDownJob(), stop);
  cell.sims[0].ur->arm().SetModeChangeHook(nullptr);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().stage(), v1::PICK_STAGE_FAILED) << Describe(reports);
  EXPECT_NE(cell.Mode(0), ur::RobotMode::kRunning) << "the brakes were released after the stop";
  EXPECT_EQ(cell.sims[0].ur->motion_commands_received(), 0u);
}

}  // namespace
}  // namespace graspd::bridge
