#pragma once
// Recovers the pinhole projection of an organized cloud from the cloud itself
// (u = fx x / z + cx, v = fy y / z + cy, fitted by least squares on a sample of
// its finite points), so image boxes and image-space grasps can be reported
// for clouds that arrive without intrinsics. Thread-safe, pure.

#include <optional>

#include <Eigen/Core>

#include "core/cloud/point_cloud.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"

namespace graspd {

struct PinholeProjection {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  // Pixel of a point in the cloud frame; std::nullopt behind the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p) const {
    if (!(p.z() > 1e-9)) return std::nullopt;
    return Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  }
};

// The grasp drawn in the image: centre, closing-axis angle, opening and jaw
// (finger width) lengths in pixels; all zero when a point is behind the camera.
ImageGrasp ProjectGrasp(const Grasp& grasp, const Gripper& gripper, const PinholeProjection& cam);

// std::nullopt for unorganized clouds, too few finite points, or a fit whose
// residual shows the cloud is not a pinhole image in its own frame.
std::optional<PinholeProjection> EstimateProjection(const PointCloud& cloud);

}  // namespace graspd
