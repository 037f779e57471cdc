#pragma once
// One PNG per attempt (graspd-sim-bench --out): the rendered colour image beside the depth image,
// the executed grasp drawn on both (the two fingers' inner faces as bars, the approach as a line
// from the pre-grasp), and the outcome as a caption. OpenCV stays in the .cc.

#include <string>

#include "sim/protocol/clutter_removal.h"

namespace graspd::sim {

// Writes `path`; false when the file cannot be written.
bool WriteAttemptImage(const std::string& path, const RenderedFrame& frame,
                       const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                       const AttemptRecord& record, double finger_width_m);

}  // namespace graspd::sim
