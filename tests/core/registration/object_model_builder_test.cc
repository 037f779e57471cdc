#include "core/registration/object_model_builder.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/io/rgbd_image.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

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

std::vector<Pose> SlambookPoses() {
  std::ifstream in(testing::DataPath("rgbd/slambook2_ch5/pose.txt"));
  std::vector<Pose> poses;
  double tx, ty, tz, qx, qy, qz, qw;
  while (in >> tx >> ty >> tz >> qx >> qy >> qz >> qw) {
    Pose X_WC = Pose::Identity();
    X_WC.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    X_WC.translation() = Eigen::Vector3d(tx, ty, tz);
    poses.push_back(X_WC);
  }
  return poses;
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

// Room scale: 1 cm voxels keep a view to about 20k points (ICP uses 2000 of them).
ObjectModelConfig RoomConfig() {
  ObjectModelConfig c;
  c.voxel_size_m = 0.01;
  c.max_correspondence_m = 0.03;
  c.max_fitness_m = 0.015;
  c.max_rotation_deg = 10.0;
  c.max_translation_m = 0.1;
  c.min_overlap = 0.2;
  c.restart_overlap = 0.05;
  c.min_agreement = 0.75;
  c.search_distance_m = 0.6;
  c.icp_iterations = 20;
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

  ObjectModelBuilder builder(RoomConfig());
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
  ObjectModelBuilder builder(RoomConfig());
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

// ---- synthetic object: an asymmetric bracket (three unequal plates and a ball), 3 mm grid

PointCloud Bracket(const Pose& X_WO = Pose::Identity()) {
  std::vector<Eigen::Vector3f> p_O;
  constexpr float kStep = 0.003f;
  for (float a = 0; a <= 0.20f; a += kStep) {
    for (float b = 0; b <= 0.12f; b += kStep) p_O.emplace_back(a, b, 0.0f);  // base
    for (float b = 0; b <= 0.08f; b += kStep) p_O.emplace_back(a, 0.0f, b);  // back
  }
  for (float a = 0; a <= 0.12f; a += kStep) {
    for (float b = 0; b <= 0.15f; b += kStep) p_O.emplace_back(0.0f, a, b);  // side
  }
  for (float u = 0; u < 2 * kPi; u += 0.1f) {
    for (float v = 0.1f; v < kPi; v += 0.1f) {
      p_O.emplace_back(0.14f + 0.025f * std::sin(v) * std::cos(u),
                       0.07f + 0.025f * std::sin(v) * std::sin(u), 0.03f + 0.025f * std::cos(v));
    }
  }
  const Eigen::Isometry3f X = X_WO.cast<float>();
  for (Eigen::Vector3f& p : p_O) p = X * p;
  return PointCloud::Unorganized(std::move(p_O), "W");
}

Pose Offset(double deg, const Eigen::Vector3d& shift_m) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(deg * kPi / 180.0, Eigen::Vector3d(1, 2, 3).normalized())
                   .toRotationMatrix();
  X.translation() = shift_m;
  return X;
}

TEST(ObjectModelBuilderTest, SmallOffsetIsCorrected) {
  ObjectModelBuilder builder;
  const Result<ModelUpdate> first = builder.AddView(Bracket());
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->status, ViewStatus::kInitialized);
  EXPECT_STREQ(ViewStatusName(first->status), "initialized");
  // Turned by 3 degrees about a point near the bracket and shifted by 1.5 cm.
  const Pose X_offset = Offset(3.0, Eigen::Vector3d(0.01, -0.005, 0.01));
  const Result<ModelUpdate> second = builder.AddView(Bracket(X_offset));
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->status, ViewStatus::kAccepted) << second->reason;
  EXPECT_GT(second->overlap, 0.95);
  EXPECT_LT(second->fitness_m, 0.002);
  EXPECT_NEAR(second->rotation_deg, 3.0, 0.3);
  // The correction undoes the offset: corrected view points land where they belong.
  const Pose X_residual = second->X_WV_correction * X_offset;
  const Eigen::Vector3d p(0.2, 0.12, 0.0);
  EXPECT_LT((X_residual * p - p).norm(), 0.002);
  // The same surfaces, mostly the same voxels: the model barely grows.
  EXPECT_LT(second->model_points, first->model_points * 13 / 10);  // 2x if merged uncorrected
  EXPECT_EQ(second->views_in_model, 2u);
  // The collision box holds the bracket.
  EXPECT_NEAR(second->collision_box_W.size_m.maxCoeff(), 0.2 * std::sqrt(1.0 + 0.6 * 0.6), 0.05);
}

TEST(ObjectModelBuilderTest, LargeOffsetIsRejectedAndTheModelKept) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const std::size_t before = builder.model().size();
  // 8 cm: beyond max_translation_m (5 cm), within the search (20 cm).
  const Result<ModelUpdate> shifted = builder.AddView(Bracket(Offset(0.0, {0.05, 0.05, 0.04})));
  ASSERT_TRUE(shifted.ok());
  EXPECT_EQ(shifted->status, ViewStatus::kRejected);
  EXPECT_NE(shifted->reason.find("max_translation_m"), std::string::npos) << shifted->reason;
  EXPECT_NEAR(shifted->translation_m, std::sqrt(0.05 * 0.05 * 2 + 0.04 * 0.04), 0.005);
  EXPECT_EQ(builder.model().size(), before);

  const Result<ModelUpdate> turned = builder.AddView(Bracket(Offset(20.0, {0.0, 0.0, 0.0})));
  ASSERT_TRUE(turned.ok());
  EXPECT_EQ(turned->status, ViewStatus::kRejected);
  EXPECT_NE(turned->reason.find("max_rotation_deg"), std::string::npos) << turned->reason;
  EXPECT_EQ(builder.model().size(), before);
}

TEST(ObjectModelBuilderTest, FarAwayViewRestartsTheModel) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const Result<ModelUpdate> moved = builder.AddView(Bracket(Offset(0.0, {1.0, 0.0, 0.0})));
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved->status, ViewStatus::kRestarted);
  EXPECT_NE(moved->reason.find("restart_overlap"), std::string::npos) << moved->reason;
  EXPECT_EQ(moved->views_in_model, 1u);
  EXPECT_NEAR(moved->centroid_W.x(), 1.0 + 0.08, 0.05);
}

TEST(ObjectModelBuilderTest, RepeatedRejectionsRestart) {
  ObjectModelConfig config;
  config.restart_after_rejections = 2;
  ObjectModelBuilder builder(config);
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const PointCloud shifted = Bracket(Offset(0.0, {0.05, 0.05, 0.04}));
  const Result<ModelUpdate> first = builder.AddView(shifted);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->status, ViewStatus::kRejected);
  const Result<ModelUpdate> second = builder.AddView(shifted);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->status, ViewStatus::kRestarted);
  EXPECT_NE(second->reason.find("restart_after_rejections"), std::string::npos) << second->reason;
  // The model is now the shifted view: it matches exactly.
  const Result<ModelUpdate> third = builder.AddView(shifted);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(third->status, ViewStatus::kAccepted) << third->reason;
  EXPECT_EQ(third->views_in_model, 2u);
}

TEST(ObjectModelBuilderTest, ModelStaysWithinMaxPoints) {
  ObjectModelConfig config;
  config.max_model_points = 500;
  ObjectModelBuilder builder(config);
  const Result<ModelUpdate> u = builder.AddView(Bracket());
  ASSERT_TRUE(u.ok());
  EXPECT_LE(u->model_points, 500u);
  EXPECT_GT(u->model_points, 100u);
  const Result<ModelUpdate> again = builder.AddView(Bracket(Offset(1.0, {0.003, 0.0, 0.0})));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->status, ViewStatus::kAccepted) << again->reason;
  EXPECT_LE(builder.model().size(), 500u);
}

TEST(ObjectModelBuilderTest, GicpAlsoCorrectsASmallOffset) {
  ObjectModelConfig config;
  config.use_gicp = true;
  ObjectModelBuilder builder(config);
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const Pose X_offset = Offset(2.0, Eigen::Vector3d(0.008, 0.0, -0.005));
  const Result<ModelUpdate> u = builder.AddView(Bracket(X_offset));
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->status, ViewStatus::kAccepted) << u->reason;
  const Eigen::Vector3d p(0.2, 0.12, 0.0);
  EXPECT_LT((u->X_WV_correction * X_offset * p - p).norm(), 0.003);
}

TEST(ObjectModelBuilderTest, BadInputIsRejectedAndTheModelKept) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const std::size_t before = builder.model().size();

  PointCloud inconsistent = Bracket();
  inconsistent.width = 7;
  Result<ModelUpdate> u = builder.AddView(inconsistent, "views[3]");
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(u.error().field, "views[3]");

  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> few(50, Eigen::Vector3f(nan, 0, 0));
  for (int i = 0; i < 9; ++i) few[i] = Eigen::Vector3f(0.01f * i, 0, 0);
  u = builder.AddView(PointCloud::Unorganized(few));
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().field, "view");
  EXPECT_NE(u.error().message.find("9 finite points"), std::string::npos) << u.error().message;
  EXPECT_EQ(builder.model().size(), before);

  builder.Reset();
  EXPECT_TRUE(builder.model().empty());
  u = builder.AddView(Bracket());
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->status, ViewStatus::kInitialized);
}

TEST(ObjectModelBuilderTest, InvalidConfigNamesTheMember) {
  ObjectModelConfig config;
  config.voxel_size_m = 0.0;
  ObjectModelBuilder builder(config);
  const Result<ModelUpdate> u = builder.AddView(Bracket());
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().field, "config.voxel_size_m");

  const auto field_of = [](ObjectModelConfig c) {
    const MaybeError e = ValidateObjectModelConfig(c);
    return e ? e->field : std::string();
  };
  ObjectModelConfig c;
  EXPECT_EQ(field_of(c), "");
  c.restart_overlap = 0.5;  // above min_overlap
  EXPECT_EQ(field_of(c), "restart_overlap");
  c = {};
  c.search_distance_m = 0.01;  // below max_correspondence_m
  EXPECT_EQ(field_of(c), "search_distance_m");
  c = {};
  c.max_rotation_deg = 200.0;
  EXPECT_EQ(field_of(c), "max_rotation_deg");
  c = {};
  c.min_agreement = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(c), "min_agreement");
  c = {};
  c.restart_after_rejections = 0;
  EXPECT_EQ(field_of(c), "restart_after_rejections");
}

}  // namespace
}  // namespace graspd
