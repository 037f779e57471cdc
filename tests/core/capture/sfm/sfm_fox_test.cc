// ReconstructSparse on the real instant-ngp fox capture (50 phone frames,
// COLMAP poses, OpenCV distortion), loaded with graspd's own reader.
#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include "core/capture/sfm/sfm_frame_pairs.h"
#include "core/capture/sfm/sparse_reconstruction.h"
#include "tests/support/phone_capture.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(SparseReconstructionFox, ThousandsOfPointsAroundWhatTheCamerasLookAt) {
  GRASPD_REQUIRE_DATA(testing::FoxCaptureDir() / "transforms.json");
  Result<testing::PhoneCapture> capture = testing::LoadFoxCapture();
  ASSERT_TRUE(capture.ok()) << capture.error().ToString();
  ASSERT_EQ(capture->frames.size(), 50u);
  EXPECT_EQ(capture->skipped, 17u);

  Result<SparseReconstruction> result = ReconstructSparse(capture->frames, capture->camera);
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  const SparseReconstruction& sfm = *result;
  for (const StageTiming& t : sfm.timings) std::cout << t.stage << " " << t.ms << " ms\n";
  for (const std::string& w : sfm.warnings) std::cout << "warning: " << w << "\n";

  EXPECT_GT(sfm.points_W.size(), 5000u);
  EXPECT_GE(sfm.frames_used, 47u);
  double reprojection = 0.0;
  std::size_t long_tracks = 0;
  for (std::size_t i = 0; i < sfm.points_W.size(); ++i) {
    reprojection += sfm.reprojection_error_px[i];
    if (sfm.track_length[i] >= 3) ++long_tracks;
  }
  reprojection /= static_cast<double>(sfm.points_W.size());
  EXPECT_LT(reprojection, 1.0);
  EXPECT_GT(long_tracks, sfm.points_W.size() / 3);

  // Most points near the point the optical axes converge on: within the
  // cameras' median distance to it.
  std::vector<Pose> X_WC;
  for (const CaptureFrame& frame : capture->frames) X_WC.push_back(frame.X_WC);
  const std::optional<Eigen::Vector3d> focus = ConvergencePoint(X_WC);
  ASSERT_TRUE(focus.has_value());
  std::vector<double> camera_distances;
  for (const Pose& X : X_WC) camera_distances.push_back((X.translation() - *focus).norm());
  std::sort(camera_distances.begin(), camera_distances.end());
  const double median_camera_distance = camera_distances[camera_distances.size() / 2];
  std::size_t near = 0;
  for (const Eigen::Vector3f& p : sfm.points_W.points) {
    if ((p.cast<double>() - *focus).norm() < median_camera_distance) ++near;
  }
  const double near_fraction = static_cast<double>(near) / static_cast<double>(sfm.points_W.size());
  std::cout << "points " << sfm.points_W.size() << " frames_used " << sfm.frames_used
            << " mean reprojection " << reprojection << " px, track>=3 " << long_tracks
            << ", near fraction " << near_fraction << ", median camera distance "
            << median_camera_distance << " m\n";
  EXPECT_GT(near_fraction, 0.8);
}

}  // namespace
}  // namespace graspd
