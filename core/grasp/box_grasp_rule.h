#pragma once
// Pipeline A's grasp rule (docs/architecture.md, Pipeline A) on a support-aligned object box:
// the target is the object's centroid; when the box is lower than it is wide
// and long the hand comes from the top (approach = -support normal), otherwise
// from the side (approach horizontal, from the sensor's side of the object).
// The jaws close across one horizontal box axis; the opening is the box's
// extent across the jaws plus the gripper's margin. Both horizontal closing
// axes are tried, the narrower first; an object too wide for the gripper either
// way gets no grasp and a reason. Thread-safe, pure.

#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd {

struct BoxGraspInput {
  OrientedBox box;                  // z along the support normal (FitSupportAlignedBox)
  Eigen::Vector3d centroid_F;       // grasp target
  Eigen::Vector3d up_F;             // support normal, away from the table
  Eigen::Vector3d sensor_origin_F;  // where the object is seen from
  std::uint32_t object_id = 0;
};

struct BoxGraspResult {
  std::vector<Grasp> grasps;    // best first; empty when none fits
  std::string no_grasp_reason;  // set when grasps is empty
};

BoxGraspResult PlanBoxGrasps(const BoxGraspInput& input, const Gripper& gripper);

}  // namespace graspd
