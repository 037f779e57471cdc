#pragma once
// The virtual depth camera's viewpoints (docs/architecture.md, Pipeline D): one top-down view
// and (count - 1) views tilted by tilt_deg from it, evenly spaced in azimuth
// around the vertical through the object centre, every one looking at the
// centre from the same distance. Camera frames use OpenCV axes (z forward,
// y down in the image); for tilted views image "down" is the world's down
// projected onto the image plane. The first side view's azimuth is along
// `azimuth_zero_W` (projected onto the ground; any horizontal direction when
// it is vertical or zero). Thread-safe (pure).

#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct VirtualView {
  std::string name;  // "top", "side_000", "side_045", ... (azimuth in degrees)
  Pose X_WC = Pose::Identity();
};

// Camera distance at which a sphere of `radius_m` fits in the image (its
// angular radius equals the narrowest half field of view from the principal
// point), times `margin`.
double FitDistance(double radius_m, const PinholeIntrinsics& intrinsics, double margin);

// Precondition: up_W non-zero; count >= 1.
std::vector<VirtualView> MakeVirtualViews(const Eigen::Vector3d& center_W,
                                          const Eigen::Vector3d& up_W, double distance_m, int count,
                                          double tilt_deg, const Eigen::Vector3d& azimuth_zero_W);

}  // namespace graspd
