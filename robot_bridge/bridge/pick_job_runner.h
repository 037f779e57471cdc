#pragma once
// Runs one PickJob from graspd on the cell's arms (docs/architecture.md,
// Pipeline B and robot_bridge/): the
// grasps (cell frame) are checked (finite poses, gripper range), the arm is
// chosen by pipeline B's rule (the hand closest to the mean grasp position,
// with UR IK reachability; core/arms ChooseArm), only that arm is readied
// (EnsureReady; powered on and its brakes released only when its cell entry
// says auto_enable: true, otherwise an arm that is not RUNNING fails with that
// reason), and the pick sequence runs on it; when that arm is not ready or
// cannot execute any grasp before moving (unsafe or unreachable), the next arm
// in ChooseArm's order tries. `stop` is checked between the steps (a stop while
// readying leaves the brakes applied; FAILED "stopped"). Progress is reported
// as JobProgress messages; the last one is FAILED, PLACED, or LIFTED for a job
// without a place pose. Blocking; call from the job thread.

#include <atomic>
#include <functional>
#include <vector>

#include "graspd/v1/robot_service.pb.h"
#include "robot_bridge/bridge/bridge_arm.h"
#include "robot_bridge/bridge/cell/cell_config.h"

namespace graspd::bridge {

using ProgressSink = std::function<void(const v1::JobProgress&)>;

void RunPickJob(const v1::PickJob& job, const std::vector<BridgeArm*>& arms, const CellConfig& cell,
                const ProgressSink& report, const std::atomic<bool>& stop);

}  // namespace graspd::bridge
