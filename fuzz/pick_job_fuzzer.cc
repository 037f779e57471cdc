// Bytes as a PickJob, the message graspd-bridge receives on its Attach stream,
// through what the bridge does before anything moves: ToPickJobSpec (the
// bridge's own checks of graspd's values) and PlanPick for each grasp on a
// default UR5 cell from its home joints. Invariant, the one the robot depends
// on: every trajectory of an accepted plan passes CheckTrajectory again from
// the joints the previous segment ends at, and the opening and force lie in
// the gripper's range — no NaN, no jump, nothing outside the workspace, no
// speed over the caps.
#include <algorithm>
#include <cstdint>

#include "core/common/check.h"
#include "graspd/v1/robot_service.pb.h"
#include "robot_bridge/bridge/bridge_arm.h"
#include "robot_bridge/bridge/pick_job_spec.h"
#include "robot_bridge/motion/motion_limits.h"
#include "robot_bridge/motion/pick_plan.h"

namespace {

using graspd::JointTrajectory;
using graspd::JointVector;

// Returns the joints the segment ends at.
JointVector CheckSegment(const JointTrajectory& segment, const graspd::ArmSafetyConfig& safety,
                         const JointVector& q_from) {
  GRASPD_CHECK(
      !graspd::CheckTrajectory(segment, safety, graspd::EffectiveCaps(safety), q_from).has_value());
  return segment.back().q;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  graspd::v1::PickJob job;
  if (!job.ParseFromArray(data, static_cast<int>(size))) return 0;
  static const graspd::bridge::CellConfig cell = [] {
    graspd::bridge::CellConfig c;
    c.robot_name = "fuzz-cell";
    c.arms.emplace_back().name = "arm";
    return c;
  }();
  static const graspd::ArmSafetyConfig safety =
      graspd::bridge::MakeArmSafetyConfig(cell.arms[0], cell);
  static const graspd::GripperRange gripper;

  graspd::Result<graspd::PickJobSpec> spec = graspd::bridge::ToPickJobSpec(job, cell);
  if (!spec.ok()) {
    GRASPD_CHECK(!spec.error().field.empty());
    return 0;
  }
  // A few grasps are enough to reach every code path; planning each costs IK and checks.
  const std::size_t grasps = std::min<std::size_t>(spec->grasps_W.size(), 3);
  for (std::size_t i = 0; i < grasps; ++i) {
    const JointVector& home = cell.arms[0].home_q;
    graspd::Result<graspd::PickPlan> plan =
        graspd::PlanPick(*spec, spec->grasps_W[i], home, safety, gripper);
    if (!plan.ok()) continue;
    GRASPD_CHECK(plan->opening_m >= gripper.min_width_m && plan->opening_m <= gripper.max_width_m);
    GRASPD_CHECK(plan->force_n >= gripper.min_force_n && plan->force_n <= gripper.max_force_n);
    const JointVector at_grasp =
        CheckSegment(plan->approach, safety, CheckSegment(plan->to_pregrasp, safety, home));
    CheckSegment(plan->retreat, safety, at_grasp);
    const JointVector lifted = CheckSegment(plan->lift, safety, at_grasp);
    if (plan->place) {
      const JointVector down = CheckSegment(plan->place_down, safety,
                                            CheckSegment(plan->to_above_place, safety, lifted));
      CheckSegment(plan->place_up, safety, down);
    }
  }
  return 0;
}
