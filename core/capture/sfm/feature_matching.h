#pragma once
// ORB features of one phone frame and their matching between two frames with
// known poses (pipeline D's sparse reconstruction). Keypoints are detected on
// the image downscaled to a maximum side, then expressed in full-resolution
// pixels and undistorted with the camera model, so every later step works on
// an ideal pinhole camera with the model's K. Matching is guided by the known
// relative pose: for each keypoint of A, only the keypoints of B within
// max_epipolar_px of its epipolar line are candidates (a grid finds them);
// Lowe's ratio test among those candidates (wallpaper-like repeated texture
// defeats a global ratio test), an absolute Hamming bound, then one match per
// keypoint of B (the closest) and a symmetric epipolar check. Thread-safe (no
// shared state): callers run frames and pairs in parallel.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/capture/sfm/capture_types.h"
#include "core/common/geometry.h"

namespace graspd {

inline constexpr std::size_t kOrbDescriptorBytes = 32;

struct FrameFeatures {
  std::vector<Eigen::Vector2d> undistorted_px;  // ideal pinhole pixels (the model's K)
  std::vector<Eigen::Vector2f> image_px;        // as detected, full-resolution image pixels
  std::vector<std::uint8_t> descriptors;        // kOrbDescriptorBytes per keypoint
  std::size_t size() const { return undistorted_px.size(); }
};

// `image` must have the camera's size (callers validate). An image with no
// texture gives no features.
FrameFeatures ExtractOrbFeatures(const ColorImage& image, const CaptureCameraModel& camera,
                                 int max_features, double max_image_side_px);

// The fundamental matrix F_BA of two views of one pinhole K: x_B^T F_BA x_A = 0
// for pixels x of the same point; X_WA, X_WB camera poses (OpenCV axes).
Eigen::Matrix3d FundamentalFromPoses(const Eigen::Matrix3d& K, const Pose& X_WA, const Pose& X_WB);

// Pixel distance of x_B to the epipolar line of x_A, and of x_A to x_B's; the larger.
double EpipolarDistancePx(const Eigen::Matrix3d& F_BA, const Eigen::Vector2d& x_A,
                          const Eigen::Vector2d& x_B);

struct KeypointMatch {
  std::uint32_t a = 0, b = 0;  // keypoint indices in frames A and B
};

// Matches farther apart than this (of 256 bits) are never taken.
inline constexpr int kMaxHammingDistance = 80;

struct MatchCounts {
  std::size_t candidates = 0;    // (A, B) keypoint pairs within the epipolar band
  std::size_t ratio_passed = 0;  // keypoints of A whose best candidate passed the ratio test
  std::size_t matches = 0;       // returned
};

std::vector<KeypointMatch> MatchOrbFeatures(const FrameFeatures& a, const FrameFeatures& b,
                                            const Eigen::Matrix3d& F_BA, double ratio,
                                            double max_epipolar_px, MatchCounts* counts = nullptr);

// Camera matrix of the model's intrinsics.
Eigen::Matrix3d CameraMatrix(const PinholeIntrinsics& intrinsics);

}  // namespace graspd
