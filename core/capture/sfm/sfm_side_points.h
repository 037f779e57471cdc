#pragma once
// The points of a capture that need no matching (pipeline D): depth images
// back-projected into W, and ARKit-style feature points merged by identifier.
// Both append to a SparseReconstruction (points, colours, track lengths,
// reprojection errors kept in step). Thread-safe (no shared state).

#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/capture/sfm/sparse_reconstruction.h"

namespace graspd {

// Projects p_C (OpenCV axes) to full-resolution image pixels with the camera's
// distortion (k1 k2 p1 p2 [k3]); false when behind the camera.
bool ProjectWithDistortion(const CaptureCameraModel& camera, const Eigen::Vector3d& p_C,
                           Eigen::Vector2d* uv_px);

// Every stride-th depth pixel (u and v) with a finite positive depth. The
// depth image is registered to the colour image: its pinhole intrinsics are
// the camera's scaled to its size (lens distortion is not applied to depth).
// Colours from the frame's image when it has one (white otherwise).
// Returns the number of points added.
std::size_t AppendDepthPoints(const CaptureFrame& frame, const CaptureCameraModel& camera,
                              int stride_px, SparseReconstruction* out);

// Feature points with the same id in several frames become one point at their
// mean position, with the number of frames as its track length; coloured from
// the first frame whose image sees it. Non-finite points are skipped.
// Returns the number of points added.
std::size_t AppendFeaturePoints(const std::vector<CaptureFrame>& frames,
                                const CaptureCameraModel& camera, SparseReconstruction* out);

}  // namespace graspd
