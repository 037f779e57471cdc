#pragma once
// Sparse structure from motion with known camera poses (pipeline D's first
// stage): ORB features per frame (undistorted with the camera model), matching
// between overlapping frames (ratio test + the epipolar constraint from the
// known poses), triangulation with the known projections, filtering by
// reprojection error and cheirality (in front of every observing camera),
// tracks merged across frames (union of matches; a track's point is
// re-triangulated from all its observations). Frames that carry depth add
// their back-projected pixels; frames' feature points with identifiers (ARKit)
// are merged by id. Thread-safe (no shared state); uses OpenCV's thread pool.

#include <cstddef>
#include <string>
#include <vector>

#include "core/capture/sfm/capture_types.h"
#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"

namespace graspd {

struct SparseReconstructionOptions {
  int max_features_per_frame = 4000;  // ORB keypoints per image
  double max_image_side_px = 1280;    // images are downscaled to this side for features
  int neighbour_frames = 4;           // each frame is matched with this many nearest (by pose)
  double ratio_test = 0.8;            // Lowe's ratio
  double max_epipolar_px = 2.0;       // distance of a match to its epipolar line
  double max_reprojection_px = 2.0;   // of a triangulated point in every observing view
  double min_triangulation_angle_deg = 2.0;
  int min_track_length = 2;  // observations per kept point
  // Frames whose viewing directions differ by more than this are never matched.
  double max_view_angle_deg = 75.0;
  int depth_stride_px = 4;  // frames with depth: back-project every n-th pixel in u and v
};

// Points are the triangulated tracks first, then the depth pixels, then the
// merged feature points. Reprojection errors are in full-resolution pixels of
// the undistorted image; depth and feature points have none (0) and a track
// length of 1 (depth) or the number of frames that carried the id.
struct SparseReconstruction {
  PointCloud points_W;                       // unorganized, colours from the images
  std::vector<std::uint32_t> track_length;   // per point: observations
  std::vector<float> reprojection_error_px;  // per point: mean over observations
  std::size_t triangulated_points = 0;       // of which from image tracks
  std::size_t depth_points = 0;              // ... from depth images
  std::size_t feature_points = 0;            // ... from feature points merged by id
  std::size_t frames_used = 0;               // frames that contributed a point
  std::vector<std::string> warnings;         // e.g. "frame 0007.jpg: no overlap with any frame"
  std::vector<StageTiming> timings;          // features, matching, triangulation, tracks
};

// INVALID_ARGUMENT naming "frames[i].image" (size differs from the camera's),
// "frames[i].X_WC" (not a finite rigid transform), "camera.intrinsics" (non-
// positive focal length or size), "frames" (fewer than 2 frames with images and
// no depth or feature points), "options" (a value out of range, e.g. more
// than 100000 features per frame). Frames with no overlap are left out with a
// warning, not an error; no point at all is an empty cloud (the caller says why).
// DEADLINE_EXCEEDED / CANCELLED from `stop` between frames.
Result<SparseReconstruction> ReconstructSparse(const std::vector<CaptureFrame>& frames,
                                               const CaptureCameraModel& camera,
                                               const SparseReconstructionOptions& options = {},
                                               const StopToken& stop = {});

}  // namespace graspd
