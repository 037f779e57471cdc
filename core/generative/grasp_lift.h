#pragma once
// Image-space grasp → 6-D top-down grasp in the camera frame C. Thread-safe.

#include <optional>

#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"
#include "core/io/rgbd_image.h"

namespace graspd {

// Origin: the centre pixel back-projected at the median valid depth of its
// 5x5 neighbourhood (the surface the fingertips' midpoint is aimed at); +z
// along the optical axis (top-down), +x the closing direction in the image
// plane; opening = the rectangle's width at that depth (the network's width
// already includes clearance). std::nullopt when no valid depth is near the
// centre or the opening exceeds gripper.max_opening_m.
std::optional<Grasp> LiftImageGrasp(const ImageGrasp& image_grasp, const DepthImage& depth,
                                    const PinholeIntrinsics& intrinsics, const Gripper& gripper);

}  // namespace graspd
