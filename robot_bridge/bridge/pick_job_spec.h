#pragma once
// A PickJob as it arrives from graspd → the motion layer's PickJobSpec: every
// grasp pose (cell frame) finite and rigid, openings finite and >= 0, the place
// pose rigid, speed_scale in (0, 1] and lift_m in [0, 1] m after the cell's
// defaults fill the zeros. The bridge does not trust graspd: this runs before
// anything is planned or sent. INVALID_ARGUMENT naming the field
// ("job.grasps[2].pose", "job.lift_m"). Pure, thread-safe.

#include "core/common/result.h"
#include "graspd/v1/robot_service.pb.h"
#include "robot_bridge/bridge/cell/cell_config.h"
#include "robot_bridge/motion/pick_plan.h"

namespace graspd::bridge {

Result<PickJobSpec> ToPickJobSpec(const v1::PickJob& job, const CellConfig& cell);

}  // namespace graspd::bridge
