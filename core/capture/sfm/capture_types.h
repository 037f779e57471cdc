#pragma once
// Pipeline D's inputs (docs/architecture.md, Pipeline D): a phone capture as decoded frames with
// known camera poses. World frame W = the capture's frame, in metres (callers
// scale capture units to metres before building these). Camera frame C uses
// OpenCV axes (x right, y down, z forward); X_WC maps p_CP to p_WP.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/io/rgbd_image.h"

namespace graspd {

// A pinhole camera with OpenCV's distortion coefficients (k1, k2, p1, p2[, k3];
// empty = none) for images of intrinsics.width_px x height_px.
struct CaptureCameraModel {
  PinholeIntrinsics intrinsics;
  std::vector<double> distortion;
};

// An ARKit-style feature point: the same id in several frames is one physical point.
struct CaptureFeaturePoint {
  std::uint64_t id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // metres
};

struct CaptureFrame {
  std::string name;                 // for diagnostics (file name)
  ColorImage image;                 // RGB8, the camera model's size
  Pose X_WC = Pose::Identity();     // camera in world, OpenCV axes, metres
  std::optional<DepthImage> depth;  // metres, registered to image (any size: scaled)
  std::vector<CaptureFeaturePoint> features;
};

}  // namespace graspd
