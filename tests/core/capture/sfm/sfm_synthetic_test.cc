// ReconstructSparse on rendered views of a textured plane (z = 0 in W, exact
// geometry by homography), its side inputs (depth, feature points) and its
// errors.
#include <algorithm>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/capture/sfm/sparse_reconstruction.h"

namespace graspd {
namespace {

constexpr double kTextureMetresPerPx = 0.001;
constexpr int kTexturePx = 1200;  // the plane spans [-0.6, 0.6] m in x and y

CaptureCameraModel Camera() {
  return CaptureCameraModel{PinholeIntrinsics{640, 480, 600, 600, 319.5, 239.5}, {}};
}

cv::Mat Texture(unsigned seed) {
  cv::Mat coarse(kTexturePx / 8, kTexturePx / 8, CV_8UC3);
  cv::theRNG().state = seed;
  cv::randu(coarse, 0, 255);
  cv::Mat texture;
  cv::resize(coarse, texture, cv::Size(kTexturePx, kTexturePx), 0, 0, cv::INTER_CUBIC);
  return texture;
}

// A camera at `center` looking at `target` (OpenCV axes, y roughly down = -W's y... any up).
Pose LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - center).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  Pose X_WC = Pose::Identity();
  X_WC.linear() << x, z.cross(x), z;
  X_WC.translation() = center;
  return X_WC;
}

ColorImage Render(const cv::Mat& texture, const Pose& X_WC, const CaptureCameraModel& camera) {
  const PinholeIntrinsics& in = camera.intrinsics;
  const Pose X_CW = X_WC.inverse();
  cv::Matx33d K(in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  cv::Matx33d Rt;  // [r1 r2 t] of the plane z = 0
  for (int r = 0; r < 3; ++r) {
    Rt(r, 0) = X_CW.linear()(r, 0);
    Rt(r, 1) = X_CW.linear()(r, 1);
    Rt(r, 2) = X_CW.translation()(r);
  }
  const double offset = 0.5 * kTextureMetresPerPx - 0.5 * kTexturePx * kTextureMetresPerPx;
  const cv::Matx33d A(kTextureMetresPerPx, 0, offset, 0, kTextureMetresPerPx, offset, 0, 0, 1);
  cv::Mat image;
  cv::warpPerspective(texture, image, cv::Mat(K * Rt * A),
                      cv::Size(static_cast<int>(in.width_px), static_cast<int>(in.height_px)),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(128, 128, 128));
  ColorImage out{in.width_px, in.height_px, {}};
  out.rgb.assign(image.data, image.data + image.total() * 3);
  return out;
}

CaptureFrame PlaneFrame(const cv::Mat& texture, const Pose& X_WC, int index) {
  CaptureFrame frame;
  frame.name = "plane_" + std::to_string(index);
  frame.X_WC = X_WC;
  frame.image = Render(texture, X_WC, Camera());
  return frame;
}

// Five cameras 1 m above the plane's side (z = -1), spread by ~6°, looking at it.
std::vector<CaptureFrame> PlaneFrames(const cv::Mat& texture) {
  std::vector<CaptureFrame> frames;
  const double offsets[5][2] = {{0, 0}, {0.1, 0}, {-0.1, 0.02}, {0.05, 0.1}, {-0.05, -0.1}};
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d center(offsets[i][0], offsets[i][1], -1.0);
    frames.push_back(PlaneFrame(texture, LookAt(center, Eigen::Vector3d::Zero()), i));
  }
  return frames;
}

TEST(SparseReconstructionSynthetic, PointsLieOnThePlaneAndTracksSpanFrames) {
  const cv::Mat texture = Texture(11);
  const std::vector<CaptureFrame> frames = PlaneFrames(texture);
  Result<SparseReconstruction> result = ReconstructSparse(frames, Camera());
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  const SparseReconstruction& sfm = *result;
  ASSERT_GT(sfm.points_W.size(), 300u);
  EXPECT_EQ(sfm.triangulated_points, sfm.points_W.size());
  EXPECT_EQ(sfm.frames_used, 5u);
  EXPECT_TRUE(sfm.warnings.empty());
  ASSERT_EQ(sfm.track_length.size(), sfm.points_W.size());
  ASSERT_EQ(sfm.reprojection_error_px.size(), sfm.points_W.size());
  ASSERT_EQ(sfm.points_W.colors.size(), sfm.points_W.size());
  std::vector<double> off_plane;
  std::size_t long_tracks = 0;
  double reprojection = 0.0;
  for (std::size_t i = 0; i < sfm.points_W.size(); ++i) {
    off_plane.push_back(std::abs(sfm.points_W.points[i].z()));
    if (sfm.track_length[i] >= 3) ++long_tracks;
    reprojection += sfm.reprojection_error_px[i];
    EXPECT_LE(sfm.reprojection_error_px[i], 2.0f);
  }
  std::sort(off_plane.begin(), off_plane.end());
  // Depth error at 1 m with f = 600 px and a 0.1 m baseline: 17 mm per pixel
  // of disparity error; ORB keypoints sit within a few tenths of a pixel.
  EXPECT_LT(off_plane[off_plane.size() / 2], 0.005);
  EXPECT_LT(off_plane[off_plane.size() * 95 / 100], 0.025);
  EXPECT_GT(long_tracks, sfm.points_W.size() / 4) << "points seen in 3+ frames are one point";
  EXPECT_LT(reprojection / static_cast<double>(sfm.points_W.size()), 1.0);
  std::vector<std::string> stages;
  for (const StageTiming& t : sfm.timings) {
    stages.push_back(t.stage);
    std::cout << t.stage << " " << t.ms << " ms\n";
  }
  std::cout << sfm.points_W.size() << " points, " << long_tracks << " seen in 3+ frames\n";
  EXPECT_EQ(stages, (std::vector<std::string>{"sfm_features", "sfm_matching", "sfm_tracks",
                                              "sfm_triangulation"}));
}

TEST(SparseReconstructionSynthetic, AFrameWithNoOverlapIsLeftOutWithAWarning) {
  const cv::Mat texture = Texture(11);
  std::vector<CaptureFrame> frames = PlaneFrames(texture);
  // Looking away from the plane, at some other texture.
  CaptureFrame away;
  away.name = "away";
  away.X_WC = LookAt(Eigen::Vector3d(0, 0, -1.2), Eigen::Vector3d(0, 0, -3));
  away.image =
      Render(Texture(5), LookAt(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::Zero()), Camera());
  frames.push_back(away);
  Result<SparseReconstruction> result = ReconstructSparse(frames, Camera());
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(result->frames_used, 5u);
  ASSERT_EQ(result->warnings.size(), 1u);
  EXPECT_EQ(result->warnings[0], "frame away: no overlap with any frame");
}

TEST(SparseReconstructionSynthetic, TwoCamerasLookingOppositeWaysGiveAnEmptyCloud) {
  const cv::Mat texture = Texture(11);
  std::vector<CaptureFrame> frames = PlaneFrames(texture);
  frames.resize(1);
  CaptureFrame away = frames[0];
  away.name = "away";
  away.X_WC = LookAt(Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d(0, 0, -3));
  frames.push_back(away);
  Result<SparseReconstruction> result = ReconstructSparse(frames, Camera());
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_TRUE(result->points_W.empty());
  EXPECT_EQ(result->frames_used, 0u);
  EXPECT_EQ(result->warnings.size(), 2u);
}

TEST(SparseReconstructionSynthetic, DepthFramesAreBackProjected) {
  const cv::Mat texture = Texture(11);
  std::vector<CaptureFrame> frames = PlaneFrames(texture);
  frames.resize(1);
  // Depth of the plane z = 0 seen from frame 0, at half resolution.
  const Pose X_CW = frames[0].X_WC.inverse();
  const CaptureCameraModel camera = Camera();
  DepthImage depth{320, 240, {}};
  for (std::uint32_t v = 0; v < 240; ++v) {
    for (std::uint32_t u = 0; u < 320; ++u) {
      // Ray through the half-resolution pixel centre, intersected with z = 0.
      const double x = ((u + 0.5) * 2 - 0.5 - camera.intrinsics.cx_px) / camera.intrinsics.fx_px;
      const double y = ((v + 0.5) * 2 - 0.5 - camera.intrinsics.cy_px) / camera.intrinsics.fy_px;
      const Eigen::Vector3d ray_W = frames[0].X_WC.linear() * Eigen::Vector3d(x, y, 1);
      const double s = -frames[0].X_WC.translation().z() / ray_W.z();
      depth.depth_m.push_back(static_cast<float>(s));
    }
  }
  depth.depth_m[0] = 0.0f;  // no return
  frames[0].depth = depth;
  SparseReconstructionOptions options;
  options.depth_stride_px = 4;
  Result<SparseReconstruction> result = ReconstructSparse(frames, camera, options);
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(result->depth_points, 80u * 60u - 1u);
  EXPECT_EQ(result->points_W.size(), result->depth_points);
  EXPECT_EQ(result->frames_used, 1u);
  for (const Eigen::Vector3f& p : result->points_W.points) EXPECT_NEAR(p.z(), 0.0, 1e-4);
  (void)X_CW;
}

TEST(SparseReconstructionSynthetic, FeaturePointsAreMergedById) {
  std::vector<CaptureFrame> frames(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].X_WC.translation() = Eigen::Vector3d(0.1 * i, 0, -1);
    frames[i].features.push_back({7, Eigen::Vector3d(0.01 * i, 0.2, 0.3)});
  }
  frames[1].features.push_back({9, Eigen::Vector3d(1, 2, 3)});
  Result<SparseReconstruction> result = ReconstructSparse(frames, Camera());
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  ASSERT_EQ(result->feature_points, 2u);
  ASSERT_EQ(result->points_W.size(), 2u);
  EXPECT_TRUE(result->points_W.points[0].isApprox(Eigen::Vector3f(0.01f, 0.2f, 0.3f), 1e-5f));
  EXPECT_EQ(result->track_length[0], 3u);
  EXPECT_EQ(result->track_length[1], 1u);
  EXPECT_EQ(result->frames_used, 3u);
}

class SparseReconstructionErrors : public ::testing::Test {
 protected:
  void SetUp() override { frames_ = PlaneFrames(Texture(11)); }
  Error ExpectError(const std::vector<CaptureFrame>& frames, const CaptureCameraModel& camera) {
    Result<SparseReconstruction> result = ReconstructSparse(frames, camera);
    EXPECT_FALSE(result.ok());
    return result.ok() ? Error{} : result.error();
  }
  std::vector<CaptureFrame> frames_;
};

TEST_F(SparseReconstructionErrors, NonRigidPose) {
  frames_[1].X_WC.linear() *= 1.1;
  const Error error = ExpectError(frames_, Camera());
  EXPECT_EQ(error.code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(error.field, "frames[1].X_WC");
}

TEST_F(SparseReconstructionErrors, NanPose) {
  frames_[3].X_WC.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ExpectError(frames_, Camera()).field, "frames[3].X_WC");
}

TEST_F(SparseReconstructionErrors, WrongImageSize) {
  frames_[2].image.width_px = 320;
  frames_[2].image.rgb.resize(320 * 480 * 3);
  const Error error = ExpectError(frames_, Camera());
  EXPECT_EQ(error.field, "frames[2].image");
  EXPECT_NE(error.message.find("320x480"), std::string::npos) << error.message;
}

TEST_F(SparseReconstructionErrors, ImageBufferTooShort) {
  frames_[0].image.rgb.resize(100);
  EXPECT_EQ(ExpectError(frames_, Camera()).field, "frames[0].image");
}

TEST_F(SparseReconstructionErrors, FewerThanTwoFrames) {
  frames_.resize(1);
  EXPECT_EQ(ExpectError(frames_, Camera()).field, "frames");
  EXPECT_EQ(ExpectError({}, Camera()).field, "frames");
}

TEST_F(SparseReconstructionErrors, BadCamera) {
  CaptureCameraModel camera = Camera();
  camera.intrinsics.fx_px = 0;
  EXPECT_EQ(ExpectError(frames_, camera).field, "camera.intrinsics");
  camera = Camera();
  camera.distortion = {0.1, 0.2};
  EXPECT_EQ(ExpectError(frames_, camera).field, "camera.distortion");
}

TEST_F(SparseReconstructionErrors, StopTokenCancels) {
  const StopToken stop([] { return std::optional<ErrorCode>(ErrorCode::kCancelled); });
  Result<SparseReconstruction> result = ReconstructSparse(frames_, Camera(), {}, stop);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace graspd
