#include "core/registration/object_model_builder.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/io/rgbd_image.h"
#include "tests/core/registration/slambook_room.h"
#include "tests/support/test_data.h"

// ObjectModelBuilder on real RGB-D frames: the model grows, corrupted poses
// are rejected, scene changes restart it. Each view's verdict, measures and
// time are printed.

namespace graspd {
namespace {

using testing::SlambookPoses;

constexpr double kPi = 3.14159265358979323846;

// ---- real frames: slambook2 ch. 5 (5 views of a room with camera-to-world poses)

PinholeIntrinsics SlambookIntrinsics() {
  PinholeIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = 518.0;
  k.fy_px = 519.0;
  k.cx_px = 325.5;
  k.cy_px = 253.5;
  return k;
}

// A 16-bit depth file as a world-frame cloud: every `step`-th pixel closer than
// max_depth_m, back-projected with `k` and moved by X_WC. Empty on failure.
PointCloud DepthView(const std::string& path, const PinholeIntrinsics& k, double depth_scale_m,
                     const Pose& X_WC, int step = 2, float max_depth_m = 3.0f) {
  const cv::Mat depth = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (depth.empty() || depth.type() != CV_16UC1) return {};
  ImageView view;
  view.width_px = static_cast<std::uint32_t>(depth.cols);
  view.height_px = static_cast<std::uint32_t>(depth.rows);
  view.encoding = ImageEncoding::kDepthU16;
  view.data = std::string_view(reinterpret_cast<const char*>(depth.data), depth.total() * 2);
  view.depth_scale_m = depth_scale_m;
  const Result<RgbdImages> images = DecodeRgbd(view, nullptr, k);
  if (!images.ok()) return {};
  const PointCloud cloud_C = BackProjectRgbd(*images);
  std::vector<Eigen::Vector3f> points_W;
  const Eigen::Isometry3f Xf = X_WC.cast<float>();
  for (std::uint32_t v = 0; v < cloud_C.height; v += step) {
    for (std::uint32_t u = 0; u < cloud_C.width; u += step) {
      const Eigen::Vector3f& p_C = cloud_C.points[std::size_t{v} * cloud_C.width + u];
      if (IsFinite(p_C) && p_C.z() < max_depth_m) points_W.push_back(Xf * p_C);
    }
  }
  return PointCloud::Unorganized(std::move(points_W), "W");
}

PointCloud SlambookView(int index, const Pose& X_WC) {
  return DepthView(
      testing::DataPath("rgbd/slambook2_ch5/depth/" + std::to_string(index + 1) + ".pgm").string(),
      SlambookIntrinsics(), 0.001, X_WC);
}

// The room config with the agreement threshold pinned where these tests were written (0.75).
ObjectModelConfig SlambookConfig() {
  ObjectModelConfig c = testing::RoomConfig();
  c.min_agreement = 0.75;
  return c;
}

Result<ModelUpdate> AddTimed(ObjectModelBuilder& builder, const PointCloud& view,
                             const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  Result<ModelUpdate> u = builder.AddView(view);
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (u.ok()) {
    std::cout << what << ": " << ViewStatusName(u->status) << ", overlap " << u->overlap
              << ", agreement " << u->agreement << ", fitness " << u->fitness_m << " m, correction "
              << u->rotation_deg << " deg / " << u->translation_m << " m, view " << u->view_points
              << " pts, model " << u->model_points << " pts, " << ms << " ms (" << cpu_ms
              << " ms CPU). " << u->reason << "\n";
  }
  return u;
}

Eigen::Vector3f CentroidOf(const PointCloud& cloud) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& p : cloud.points) c += p;
  return c / static_cast<float>(cloud.size());
}

// `cloud` turned by `deg` about a horizontal axis through its centroid, then
// shifted. (About the vertical y, the floor would stay on the floor.)
PointCloud Corrupted(PointCloud cloud, double deg, const Eigen::Vector3f& shift_m) {
  const Eigen::Vector3f c = CentroidOf(cloud);
  const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(deg * kPi / 180.0),
                                              Eigen::Vector3f(1, 0, 1).normalized())
                                .toRotationMatrix();
  for (Eigen::Vector3f& p : cloud.points) p = R * (p - c) + c + shift_m;
  return cloud;
}

TEST(ObjectModelBuilderSlambookTest, GrowsRejectsCorruptedPosesRestartsOnSceneChange) {
  const auto depth = testing::DataPath("rgbd/slambook2_ch5/depth/5.pgm");
  const auto tum = testing::DataPath("rgbd/open3d/TUM_depth.png");
  GRASPD_REQUIRE_DATA(depth);
  GRASPD_REQUIRE_DATA(tum);
  const std::vector<Pose> poses = SlambookPoses();
  ASSERT_EQ(poses.size(), 5u);

  ObjectModelBuilder builder(SlambookConfig());
  std::size_t model_points = 0;
  PointCloud last_view;
  for (int i = 0; i < 5; ++i) {
    last_view = SlambookView(i, poses[i]);
    ASSERT_GT(last_view.size(), 1000u);
    const Result<ModelUpdate> u = AddTimed(builder, last_view, "view " + std::to_string(i + 1));
    ASSERT_TRUE(u.ok()) << u.error().ToString();
    EXPECT_EQ(u->status, i == 0 ? ViewStatus::kInitialized : ViewStatus::kAccepted) << u->reason;
    EXPECT_GT(u->model_points, model_points) << "the model grows with each good view";
    EXPECT_EQ(u->views_in_model, static_cast<std::size_t>(i + 1));
    // The poses are good: ICP corrects them by little.
    EXPECT_LT(u->rotation_deg, 3.0);
    EXPECT_LT(u->translation_m, 0.06);
    model_points = u->model_points;
  }

  // The last view again, its pose corrupted: turned by 30 degrees, or shifted by 0.3 m.
  const Result<ModelUpdate> turned =
      AddTimed(builder, Corrupted(last_view, 30.0, Eigen::Vector3f::Zero()), "turned 30 deg");
  ASSERT_TRUE(turned.ok());
  EXPECT_EQ(turned->status, ViewStatus::kRejected);
  EXPECT_NE(turned->reason.find("corrupted pose"), std::string::npos) << turned->reason;
  EXPECT_NEAR(turned->rotation_deg, 30.0, 2.0);
  EXPECT_EQ(turned->model_points, model_points);
  EXPECT_EQ(builder.model().size(), model_points);

  // Diagonally: along a wall or the floor a shift would slide the view onto
  // the same surfaces.
  const Eigen::Vector3f diagonal = Eigen::Vector3f::Ones().normalized() * 0.3f;
  const Result<ModelUpdate> shifted =
      AddTimed(builder, Corrupted(last_view, 0.0, diagonal), "shifted 0.3 m");
  ASSERT_TRUE(shifted.ok());
  EXPECT_EQ(shifted->status, ViewStatus::kRejected);
  EXPECT_NE(shifted->reason.find("max_translation_m"), std::string::npos) << shifted->reason;
  EXPECT_NEAR(shifted->translation_m, 0.3, 0.05);
  EXPECT_EQ(shifted->model_points, model_points);

  // A different scene (TUM office desk) seen from the same camera pose.
  PinholeIntrinsics primesense{640, 480, 525.0, 525.0, 319.5, 239.5};
  const PointCloud office = DepthView(tum.string(), primesense, 1.0 / 5000.0, poses[4]);
  const Result<ModelUpdate> changed = AddTimed(builder, office, "TUM office");
  ASSERT_TRUE(changed.ok());
  EXPECT_EQ(changed->status, ViewStatus::kRestarted);
  EXPECT_NE(changed->reason.find("scene change"), std::string::npos) << changed->reason;
  EXPECT_EQ(changed->views_in_model, 1u);
  EXPECT_LE(changed->model_points, changed->view_points);
  EXPECT_GT(changed->model_points, changed->view_points * 99 / 100);
}

TEST(ObjectModelBuilderSlambookTest, ViewShiftedByMetresRestarts) {
  const auto depth = testing::DataPath("rgbd/slambook2_ch5/depth/2.pgm");
  GRASPD_REQUIRE_DATA(depth);
  const std::vector<Pose> poses = SlambookPoses();
  ASSERT_EQ(poses.size(), 5u);
  ObjectModelBuilder builder(SlambookConfig());
  const PointCloud first = SlambookView(0, poses[0]);
  ASSERT_TRUE(builder.AddView(first).ok());
  const Result<ModelUpdate> moved =
      AddTimed(builder, Corrupted(SlambookView(1, poses[1]), 0.0, Eigen::Vector3f(3.0f, 0, 0)),
               "view 2 shifted 3 m");
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved->status, ViewStatus::kRestarted);
  EXPECT_NE(moved->reason.find("scene change"), std::string::npos) << moved->reason;
  EXPECT_EQ(moved->views_in_model, 1u);
}

}  // namespace
}  // namespace graspd
