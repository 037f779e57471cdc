#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "client/graspctl/render_ply.h"
#include "client/graspctl/render_png.h"
#include "core/io/cloud_file.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "tests/client/plan_fixture.h"

namespace graspd::graspctl {
namespace {

double ColorDistance(const cv::Vec3b& px, const cv::Scalar& c) {
  return std::abs(px[0] - c[0]) + std::abs(px[1] - c[1]) + std::abs(px[2] - c[2]);
}

TEST(FitPinholeTest, RecoversTheSyntheticCamera) {
  auto scene = SyntheticTabletopScene::Create();
  ASSERT_TRUE(scene.ok());
  auto k = FitPinhole(scene->cloud());
  ASSERT_TRUE(k);
  // Depth noise moves points along their rays, so the fit stays exact.
  EXPECT_NEAR(k->fx_px, 525.0, 0.05);
  EXPECT_NEAR(k->fy_px, 525.0, 0.05);
  EXPECT_NEAR(k->cx_px, 319.5, 0.05);
  EXPECT_NEAR(k->cy_px, 239.5, 0.05);
  EXPECT_LT(k->rms_px, 0.01);
  EXPECT_FALSE(FitPinhole(PointCloud::Unorganized({{0, 0, 1}})));
}

TEST(RenderPngTest, ImageViewDrawsBoxEdgesAndJawsOverTheCloud) {
  const PointCloud cloud = testing::TinyOrganizedCloud();
  const cv::Mat image = RenderPlan(&cloud, testing::TinyResponse());
  ASSERT_EQ(image.cols, 80);
  ASSERT_EQ(image.rows, 60);
  ASSERT_EQ(image.type(), CV_8UC3);
  // Untouched corner pixel: the wall's colour.
  EXPECT_EQ(image.at<cv::Vec3b>(2, 2), cv::Vec3b(50, 50, 50));
  // The near face's top edge (z = 0.9, y = -0.1) projects to v = 29.5 - 70 * 0.1 / 0.9 = 21.7;
  // midway along it (u = 39.5) the pixel is in the object's colour.
  double best = 1e9;
  for (int v = 20; v <= 23; ++v) {
    best = std::min(best, ColorDistance(image.at<cv::Vec3b>(v, 39), ObjectColor(1)));
  }
  EXPECT_LT(best, 60) << "no box edge near row 21.7";
  // The jaws (x = ±0.11 at z = 0.95: u = 39.5 ± 8.1) are red.
  double jaw = 1e9;
  for (int u = 46; u <= 49; ++u) {
    jaw = std::min(jaw, ColorDistance(image.at<cv::Vec3b>(30, u), cv::Scalar(0, 0, 255)));
  }
  EXPECT_LT(jaw, 60);
}

TEST(RenderPngTest, DepthShadedWithoutColoursAndTopViewWhenUnorganized) {
  PointCloud grey = testing::TinyOrganizedCloud();
  grey.colors.clear();
  const cv::Mat shaded = RenderPlan(&grey, testing::TinyResponse());
  // Nearer (the cube face) is brighter than the wall.
  EXPECT_GT(shaded.at<cv::Vec3b>(26, 36)[0], shaded.at<cv::Vec3b>(2, 2)[0]);

  PointCloud flat = testing::TinyOrganizedCloud();
  flat.height = 1;
  flat.width = static_cast<std::uint32_t>(flat.size());
  RenderOptions options;
  options.top_view_px = 200;
  const cv::Mat top = RenderPlan(&flat, testing::TinyResponse(), options);
  EXPECT_EQ(top.cols, 200);
  EXPECT_EQ(top.rows, 200);
  const cv::Mat no_cloud = RenderPlan(nullptr, testing::TinyResponse(), options);
  EXPECT_EQ(no_cloud.cols, 200);
  int coloured = 0;
  for (int v = 0; v < no_cloud.rows; ++v) {
    for (int u = 0; u < no_cloud.cols; ++u) {
      coloured += ColorDistance(no_cloud.at<cv::Vec3b>(v, u), ObjectColor(1)) < 60 ? 1 : 0;
    }
  }
  EXPECT_GT(coloured, 50);  // the footprint outline
}

TEST(RenderPngTest, WritesAReadablePng) {
  const auto path = std::filesystem::temp_directory_path() / "graspctl_render_test.png";
  const PointCloud cloud = testing::TinyOrganizedCloud();
  ASSERT_FALSE(WritePlanPng(path.string(), &cloud, testing::TinyResponse()));
  const cv::Mat back = cv::imread(path.string());
  EXPECT_EQ(back.cols, 80);
  EXPECT_EQ(back.rows, 60);
  std::filesystem::remove(path);
  MaybeError e = WritePlanPng("/nonexistent-dir/x.png", &cloud, testing::TinyResponse());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "/nonexistent-dir/x.png");
}

TEST(RenderPlyTest, ObjectPointsColouredAndGraspMarkersAdded) {
  const PointCloud cloud = testing::TinyOrganizedCloud();
  PlyMarkerOptions options;
  const PointCloud out = AnnotatedCloud(&cloud, testing::TinyResponse(), options);
  EXPECT_TRUE(out.IsConsistent());
  const cv::Scalar bgr = ObjectColor(1);
  const Rgb object_rgb{static_cast<std::uint8_t>(bgr[2]), static_cast<std::uint8_t>(bgr[1]),
                       static_cast<std::uint8_t>(bgr[0])};
  std::size_t inside = 0, jaws = 0, approach = 0, expected_inside = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    expected_inside +=
        (std::abs(p.x()) <= 0.1 && std::abs(p.y()) <= 0.1 && p.z() >= 0.89 && p.z() <= 1.01) ? 1
                                                                                             : 0;
  }
  for (const Rgb& c : out.colors) {
    inside += c == object_rgb ? 1 : 0;
    jaws += c == kJawMarkerColor ? 1 : 0;
    approach += c == kApproachMarkerColor ? 1 : 0;
  }
  EXPECT_EQ(inside, expected_inside);
  EXPECT_GT(inside, 100u);
  EXPECT_GE(jaws, 2 * 20u);  // two fingers, 0.04 m at 2 mm spacing
  EXPECT_GE(approach, 50u);  // 0.1 m at 2 mm spacing
  EXPECT_EQ(out.size(), cloud.size() + jaws + approach);
}

TEST(RenderPlyTest, WrittenFileReadsBack) {
  const auto path = std::filesystem::temp_directory_path() / "graspctl_render_test.ply";
  const PointCloud cloud = testing::TinyOrganizedCloud();
  ASSERT_FALSE(WritePlanPly(path.string(), &cloud, testing::TinyResponse()));
  auto bytes = ReadFileToString(path.string());
  ASSERT_TRUE(bytes.ok());
  auto back = ReadPly(*bytes);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->size(), AnnotatedCloud(&cloud, testing::TinyResponse()).size());
  EXPECT_TRUE(back->has_colors());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace graspd::graspctl
