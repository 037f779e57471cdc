#pragma once
// Triangulation of one 3-D point from pixel observations in cameras with known
// poses (pipeline D's sparse reconstruction). Pixels are undistorted (ideal
// pinhole K); W is the world frame, metres. A linear DLT over all views (in
// normalized image coordinates, for conditioning) followed by a few
// Gauss-Newton steps on the pixel reprojection error. A point is accepted only
// if it lies in front of every observing camera, reprojects within the
// threshold in every view, and is seen under a wide enough angle.
// Thread-safe (pure functions).

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"

namespace graspd {

// A pinhole camera: K (pixels) and the world-to-camera transform (OpenCV axes).
struct PinholeView {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Pose X_CW = Pose::Identity();

  Eigen::Vector3d CenterInWorld() const { return X_CW.inverse().translation(); }
  // Depth of p_W along the optical axis (z in C); <= 0 is behind the camera.
  double Depth(const Eigen::Vector3d& p_W) const { return (X_CW * p_W).z(); }
  Eigen::Vector2d Project(const Eigen::Vector3d& p_W) const;
};

struct PixelObservation {
  std::uint32_t view = 0;  // index into the views
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();
};

struct TriangulationOptions {
  double max_reprojection_px = 2.0;  // in every observing view
  double min_angle_deg = 2.0;        // widest angle between two observing rays
  int refine_iterations = 3;         // Gauss-Newton steps after the DLT (0 = none)
};

enum class TriangulationStatus {
  kOk,
  kDegenerate,    // fewer than 2 observations, or the linear system has no finite solution
  kBehindCamera,  // not in front of some observing camera
  kReprojection,  // reprojects too far in some view
  kSmallAngle,    // rays too close to parallel
};

const char* TriangulationStatusName(TriangulationStatus status);

struct TriangulatedPoint {
  TriangulationStatus status = TriangulationStatus::kDegenerate;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double mean_reprojection_px = 0.0;
  double max_reprojection_px = 0.0;
  double max_angle_deg = 0.0;
};

// Triangulates and checks one point. `observations[i].view` must index `views`
// (GRASPD_CHECK).
TriangulatedPoint TriangulatePoint(std::span<const PinholeView> views,
                                   std::span<const PixelObservation> observations,
                                   const TriangulationOptions& options);

// As TriangulatePoint, but while the reprojection (or cheirality) check fails
// drops the worst observation and retries, keeping at least
// `min_observations` (>= 2). `kept` receives, per observation, whether it is
// part of the accepted point.
TriangulatedPoint TriangulateRobust(std::span<const PinholeView> views,
                                    std::span<const PixelObservation> observations,
                                    const TriangulationOptions& options,
                                    std::size_t min_observations, std::vector<bool>* kept);

}  // namespace graspd
