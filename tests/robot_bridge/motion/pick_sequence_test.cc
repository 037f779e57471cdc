#include "robot_bridge/motion/pick_sequence.h"

#include <atomic>
#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace graspd {
namespace {

const JointVector kHome{0, -1.5708, 1.5708, -1.5708, -1.5708, 0};

// An arm that "executes" a trajectory instantly by jumping to its last
// waypoint, records everything it was sent, and can fail on a given call.
class RecordingArm : public ArmController {
 public:
  const std::string& name() const override { return name_; }
  Result<ArmState> State() override {
    ArmState state;
    state.actual_q = q_;
    state.target_q = q_;
    state.robot_mode = "RUNNING";
    state.program_running = true;
    return state;
  }
  MaybeError EnsureReady(const ReadyOptions&, const std::atomic<bool>&) override {
    return std::nullopt;
  }
  MaybeError Execute(const JointTrajectory& trajectory, const std::atomic<bool>& stop) override {
    executed.push_back(trajectory);
    if (on_execute) on_execute(executed.size());
    if (stop.load()) return Error{ErrorCode::kCancelled, "", "cancelled"};
    if (fail_on_call == executed.size()) {
      return Error{ErrorCode::kFailedPrecondition, "", "protective stop"};
    }
    q_ = trajectory.back().q;
    return std::nullopt;
  }
  void Stop() override { ++stops; }

  std::vector<JointTrajectory> executed;
  std::size_t fail_on_call = 0;  // 1-based; 0 = never
  std::function<void(std::size_t call)> on_execute;
  int stops = 0;

 private:
  std::string name_ = "recording";
  JointVector q_ = kHome;
};

// A gripper whose closes report the scripted grip results in turn.
class ScriptedGripper : public GripperDriver {
 public:
  struct Call {
    double width_m, force_n;
  };
  const std::string& type() const override { return type_; }
  const GripperRange& range() const override { return range_; }
  MaybeError Connect(std::chrono::milliseconds) override { return std::nullopt; }
  Result<GripperStatus> MoveTo(double width_m, double force_n, std::chrono::milliseconds) override {
    calls.push_back({width_m, force_n});
    status_ = GripperStatus{width_m, false, false};
    if (width_m <= range_.min_width_m && !grips.empty()) {
      if (grips.front()) status_ = GripperStatus{0.05, false, true};  // stopped on the object
      grips.pop_front();
    }
    return status_;
  }
  Result<GripperStatus> ReadStatus() override { return status_; }
  MaybeError Stop() override { return std::nullopt; }

  std::deque<bool> grips;  // one per close
  std::vector<Call> calls;

 private:
  std::string type_ = "scripted";
  GripperRange range_{0.0, 0.16, 3.0, 120.0};
  GripperStatus status_;
};

ArmSafetyConfig CellSafety() {
  ArmSafetyConfig config;
  config.workspace_W.min_m = Eigen::Vector3d(-1.0, -1.0, -0.05);
  config.workspace_W.max_m = Eigen::Vector3d(1.0, 1.0, 1.0);
  config.table_height_W_m = 0.0;
  config.X_FT.translation() = Eigen::Vector3d(0, 0, 0.2);
  config.cell_caps = {1.0, 8.0, 0.5};
  return config;
}

// Top-down (approach -W z, closing along W x) at p_W.
Pose TopDown(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.linear().col(0) = Eigen::Vector3d(1, 0, 0);
  X.linear().col(1) = Eigen::Vector3d(0, -1, 0);
  X.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Grasp GraspAt(const Pose& X_WG, double opening_m = 0.08, double force_n = 40) {
  Grasp g;
  g.X_FG = X_WG;
  g.opening_m = opening_m;
  g.force_n = force_n;
  return g;
}

struct Recorder {
  std::vector<PickProgressEvent> events;
  std::vector<PickStage> Stages() const {
    std::vector<PickStage> s;
    for (const PickProgressEvent& e : events) s.push_back(e.stage);
    return s;
  }
  std::function<void(const PickProgressEvent&)> Sink() {
    return [this](const PickProgressEvent& e) { events.push_back(e); };
  }
};

Eigen::Vector3d ToolAt(const JointVector& q) {
  return ToolPoseInWorld(CellSafety(), q).translation();
}

TEST(PickSequenceTest, FullPickGoesThroughEveryStageInOrder) {
  RecordingArm arm;
  ScriptedGripper gripper;
  gripper.grips = {true};
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05), 0.30, 500)};  // both above the range
  job.place_W = TopDown(-0.3, -0.4, 0.06);
  Recorder recorder;
  std::atomic<bool> stop{false};
  ASSERT_EQ(sequence.Run(job, recorder.Sink(), stop), std::nullopt);

  EXPECT_EQ(recorder.Stages(),
            (std::vector<PickStage>{PickStage::kAccepted, PickStage::kMoving, PickStage::kGrasped,
                                    PickStage::kLifted, PickStage::kPlaced}));
  EXPECT_TRUE(recorder.events[2].gripper.grip_detected);
  EXPECT_TRUE(sequence.motion_sent());
  // Pre-grasp, approach, lift, above the place, down, up: each starting where
  // the last one ended, and each within the cell's limits.
  ASSERT_EQ(arm.executed.size(), 6u);
  JointVector q = kHome;
  for (const JointTrajectory& t : arm.executed) {
    EXPECT_EQ(CheckTrajectory(t, CellSafety(), EffectiveCaps(CellSafety()), q), std::nullopt);
    q = t.back().q;
  }
  EXPECT_LT((ToolAt(arm.executed[0].back().q) - Eigen::Vector3d(-0.5, -0.1, 0.13)).norm(), 1e-6);
  EXPECT_LT((ToolAt(arm.executed[1].back().q) - Eigen::Vector3d(-0.5, -0.1, 0.05)).norm(), 1e-6);
  EXPECT_LT((ToolAt(arm.executed[2].back().q) - Eigen::Vector3d(-0.5, -0.1, 0.15)).norm(), 1e-6);
  EXPECT_LT((ToolAt(arm.executed[4].back().q) - Eigen::Vector3d(-0.3, -0.4, 0.06)).norm(), 1e-6);
  EXPECT_LT((ToolAt(arm.executed[5].back().q) - Eigen::Vector3d(-0.3, -0.4, 0.16)).norm(), 1e-6);
  // Open (clamped to 0.16 m), close at the clamped 120 N, open to release.
  ASSERT_EQ(gripper.calls.size(), 3u);
  EXPECT_DOUBLE_EQ(gripper.calls[0].width_m, 0.16);
  EXPECT_DOUBLE_EQ(gripper.calls[1].width_m, 0.0);
  EXPECT_DOUBLE_EQ(gripper.calls[1].force_n, 120.0);
  EXPECT_DOUBLE_EQ(gripper.calls[2].width_m, 0.16);
}

TEST(PickSequenceTest, MissedFirstGraspRetreatsAndTriesTheSecond) {
  RecordingArm arm;
  ScriptedGripper gripper;
  gripper.grips = {false, true};
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05)), GraspAt(TopDown(-0.45, 0.1, 0.06))};
  job.grip_force_n = 25;
  Recorder recorder;
  std::atomic<bool> stop{false};
  ASSERT_EQ(sequence.Run(job, recorder.Sink(), stop), std::nullopt);

  EXPECT_EQ(recorder.Stages(),
            (std::vector<PickStage>{PickStage::kAccepted, PickStage::kMoving, PickStage::kMissed,
                                    PickStage::kMoving, PickStage::kGrasped, PickStage::kLifted}));
  EXPECT_EQ(recorder.events[2].grasp_index, 0u);
  EXPECT_EQ(recorder.events[3].grasp_index, 1u);
  EXPECT_EQ(recorder.events[5].grasp_index, 1u);
  // Pre-grasp 0, approach 0, retreat to pre-grasp 0, pre-grasp 1, approach 1, lift 1.
  ASSERT_EQ(arm.executed.size(), 6u);
  EXPECT_LT((ToolAt(arm.executed[2].back().q) - Eigen::Vector3d(-0.5, -0.1, 0.13)).norm(), 1e-6);
  EXPECT_LT((ToolAt(arm.executed[4].back().q) - Eigen::Vector3d(-0.45, 0.1, 0.06)).norm(), 1e-6);
  EXPECT_EQ(arm.executed[3].front().q, arm.executed[2].back().q);
  // Open, close, re-open after the miss, open, close: all at the job's 25 N.
  ASSERT_EQ(gripper.calls.size(), 5u);
  for (const ScriptedGripper::Call& c : gripper.calls) EXPECT_DOUBLE_EQ(c.force_n, 25.0);
}

TEST(PickSequenceTest, UnsafeGraspIsSkippedWithoutAnyMotion) {
  RecordingArm arm;
  ScriptedGripper gripper;
  gripper.grips = {true};
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  // The first grasp puts the tool centre on the table (inside the clearance).
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.004)), GraspAt(TopDown(-0.45, 0.1, 0.06))};
  Recorder recorder;
  std::atomic<bool> stop{false};
  ASSERT_EQ(sequence.Run(job, recorder.Sink(), stop), std::nullopt);
  ASSERT_GE(recorder.events.size(), 2u);
  EXPECT_EQ(recorder.events[0].stage, PickStage::kAccepted);
  EXPECT_EQ(recorder.events[0].grasp_index, 1u);
  EXPECT_EQ(recorder.events[1].stage, PickStage::kMoving);
  EXPECT_EQ(recorder.events[1].grasp_index, 1u);
  ASSERT_EQ(arm.executed.size(), 3u);  // only grasp 1's motions
  EXPECT_EQ(arm.executed[0].front().q, kHome);
  EXPECT_LT((ToolAt(arm.executed[0].back().q) - Eigen::Vector3d(-0.45, 0.1, 0.14)).norm(), 1e-6);
}

TEST(PickSequenceTest, NoSafeGraspFailsWithEveryReasonAndSendsNothing) {
  RecordingArm arm;
  ScriptedGripper gripper;
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  // On the table; inside the box but 1.3 m from the base (beyond the reach).
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.004)), GraspAt(TopDown(0.95, 0.95, 0.1))};
  Recorder recorder;
  std::atomic<bool> stop{false};
  const MaybeError e = sequence.Run(job, recorder.Sink(), stop);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kInvalidArgument);
  EXPECT_NE(e->message.find("grasps_W[0]"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("below the table"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("grasps_W[1]"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("no inverse kinematics"), std::string::npos) << e->message;
  EXPECT_EQ(recorder.Stages(), std::vector<PickStage>{PickStage::kFailed});  // never accepted
  EXPECT_TRUE(arm.executed.empty());
  EXPECT_TRUE(gripper.calls.empty());
  EXPECT_FALSE(sequence.motion_sent());  // another arm may try
}

TEST(PickSequenceTest, ArmFailureEndsTheJobWithItsReason) {
  RecordingArm arm;
  arm.fail_on_call = 2;  // the approach
  ScriptedGripper gripper;
  gripper.grips = {true, true};
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05)), GraspAt(TopDown(-0.45, 0.1, 0.06))};
  Recorder recorder;
  std::atomic<bool> stop{false};
  const MaybeError e = sequence.Run(job, recorder.Sink(), stop);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(e->message, "protective stop");
  EXPECT_EQ(recorder.Stages().back(), PickStage::kFailed);
  EXPECT_EQ(recorder.events.back().message, "protective stop");
  EXPECT_EQ(arm.executed.size(), 2u);   // no retry, no second grasp
  EXPECT_EQ(gripper.calls.size(), 1u);  // opened, never closed
}

TEST(PickSequenceTest, StopStopsTheArmAndFails) {
  RecordingArm arm;
  ScriptedGripper gripper;
  gripper.grips = {true};
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05))};
  std::atomic<bool> stop{false};
  std::vector<PickStage> stages;
  const MaybeError e = sequence.Run(
      job,
      [&](const PickProgressEvent& event) {
        stages.push_back(event.stage);
        if (event.stage == PickStage::kGrasped) stop = true;
      },
      stop);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kCancelled);
  EXPECT_EQ(e->message, "stopped");
  EXPECT_EQ(stages.back(), PickStage::kFailed);
  EXPECT_GE(arm.stops, 1);
  EXPECT_EQ(arm.executed.size(), 2u);  // the lift never went out
}

TEST(PickSequenceTest, StopDuringAMotionStopsTheArm) {
  RecordingArm arm;
  ScriptedGripper gripper;
  PickSequence sequence(arm, gripper, CellSafety());
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05))};
  std::atomic<bool> stop{false};
  arm.on_execute = [&](std::size_t call) {
    if (call == 2) stop = true;  // during the approach
  };
  Recorder recorder;
  const MaybeError e = sequence.Run(job, recorder.Sink(), stop);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kCancelled);
  EXPECT_EQ(arm.executed.size(), 2u);
  EXPECT_TRUE(gripper.calls.size() == 1u);  // never closed
  EXPECT_GE(arm.stops, 1);
  EXPECT_EQ(recorder.Stages().back(), PickStage::kFailed);
}

TEST(PickSequenceTest, BadJobsAreRefusedBeforeAnything) {
  RecordingArm arm;
  ScriptedGripper gripper;
  PickSequence sequence(arm, gripper, CellSafety());
  std::atomic<bool> stop{false};
  PickJobSpec job;
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05))};
  job.speed_scale = 1.5;
  EXPECT_EQ(sequence.Run(job, nullptr, stop)->field, "speed_scale");
  job.speed_scale = 0.5;
  job.place_W = TopDown(std::nan(""), 0, 0);
  EXPECT_EQ(sequence.Run(job, nullptr, stop)->field, "place_W");
  job.place_W.reset();
  job.grasps_W.clear();
  EXPECT_EQ(sequence.Run(job, nullptr, stop)->field, "grasps_W");
  EXPECT_TRUE(arm.executed.empty());
  EXPECT_TRUE(gripper.calls.empty());

  ArmSafetyConfig too_fast = CellSafety();
  too_fast.cell_caps.max_joint_speed_rad_s = 5.0;
  PickSequence unsafe(arm, gripper, too_fast);
  job.grasps_W = {GraspAt(TopDown(-0.5, -0.1, 0.05))};
  EXPECT_EQ(unsafe.Run(job, nullptr, stop)->field, "safety.cell_caps.max_joint_speed_rad_s");
  EXPECT_TRUE(arm.executed.empty());
}

}  // namespace
}  // namespace graspd
