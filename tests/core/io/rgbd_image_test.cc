// RgbdToCloud: hand-made back-projection, the real TUM pair against our own
// loop over OpenCV's decode, and every size / decode error.
#include "core/io/rgbd_image.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/core/io/io_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::IsInvalidArgument;

std::string RawU16(const std::vector<std::uint16_t>& v) {
  std::string s(v.size() * 2, '\0');
  std::memcpy(s.data(), v.data(), s.size());
  return s;
}

PinholeIntrinsics FourByThree() { return {4, 3, 2.0, 4.0, 1.5, 1.0}; }

TEST(RgbdToCloudTest, HandMadeDepthBackProjectsToKnownPoints) {
  // Depth in millimetres; 0 is "no return".
  const std::string depth_bytes = RawU16({1000, 0, 2000, 500,      //
                                          1000, 1000, 1000, 1000,  //
                                          0, 4000, 0, 3000});
  const ImageView depth{4, 3, ImageEncoding::kDepthU16, depth_bytes, 0.001};
  const std::string rgb(4 * 3 * 3, '\x07');
  const ImageView color{4, 3, ImageEncoding::kRgb8, rgb, 0};
  const Result<PointCloud> r = RgbdToCloud(depth, &color, FourByThree());
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->width, 4u);
  EXPECT_EQ(r->height, 3u);
  EXPECT_EQ(r->CountFinite(), 9u);
  // x = (u - 1.5) z / 2, y = (v - 1) z / 4.
  EXPECT_TRUE(r->points[0].isApprox(Eigen::Vector3f(-0.75f, -0.25f, 1.0f)));
  EXPECT_TRUE(std::isnan(r->points[1].x()));
  EXPECT_TRUE(r->points[2].isApprox(Eigen::Vector3f(0.5f, -0.5f, 2.0f)));
  EXPECT_TRUE(r->points[6].isApprox(Eigen::Vector3f(0.25f, 0.0f, 1.0f)));
  EXPECT_TRUE(r->points[9].isApprox(Eigen::Vector3f(-1.0f, 1.0f, 4.0f)));
  EXPECT_TRUE(r->points[11].isApprox(Eigen::Vector3f(2.25f, 0.75f, 3.0f)));
  ASSERT_TRUE(r->has_colors());
  EXPECT_EQ(r->colors[5], (Rgb{7, 7, 7}));
}

TEST(RgbdToCloudTest, FloatDepthTreatsNanZeroAndNegativeAsNoReturn) {
  const std::vector<float> z = {1.f, NAN, 0.f, -1.f, 2.f, INFINITY, 1.f, 1.f, 1.f, 1.f, 1.f, 1.f};
  std::string bytes(z.size() * 4, '\0');
  std::memcpy(bytes.data(), z.data(), bytes.size());
  const ImageView depth{4, 3, ImageEncoding::kDepthF32, bytes};
  const Result<PointCloud> r = RgbdToCloud(depth, nullptr, FourByThree());
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->CountFinite(), 8u);
  EXPECT_FALSE(r->has_colors());
  EXPECT_FLOAT_EQ(r->points[4].z(), 2.f);
}

TEST(RgbdToCloudTest, TumPairMatchesOurLoopOverOpenCv) {
  const auto depth_path = testing::DataPath("rgbd/open3d/TUM_depth.png");
  const auto color_path = testing::DataPath("rgbd/open3d/TUM_color.png");
  GRASPD_REQUIRE_DATA(depth_path);
  GRASPD_REQUIRE_DATA(color_path);
  const std::string depth_png = testing::ReadFileBytes(depth_path);
  const std::string color_png = testing::ReadFileBytes(color_path);
  const PinholeIntrinsics k{640, 480, 525.0, 525.0, 319.5, 239.5};
  const ImageView depth{0, 0, ImageEncoding::kPng, depth_png, 1.0 / 5000.0};
  const ImageView color{0, 0, ImageEncoding::kPng, color_png};
  const Result<PointCloud> r = RgbdToCloud(depth, &color, k);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->width, 640u);
  ASSERT_EQ(r->height, 480u);

  const cv::Mat d = cv::imread(depth_path.string(), cv::IMREAD_UNCHANGED);
  const cv::Mat bgr = cv::imread(color_path.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(d.type(), CV_16UC1);
  std::size_t finite = 0;
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
      const std::uint16_t raw = d.at<std::uint16_t>(v, u);
      const auto& p = r->points[i];
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      ASSERT_EQ(r->colors[i], (Rgb{c[2], c[1], c[0]})) << u << "," << v;
      if (raw == 0) {
        ASSERT_FALSE(IsFinite(p)) << u << "," << v;
        continue;
      }
      ++finite;
      const double z = raw / 5000.0;
      ASSERT_NEAR(p.z(), z, 1e-6);
      ASSERT_NEAR(p.x(), (u - 319.5) * z / 525.0, 1e-6);
      ASSERT_NEAR(p.y(), (v - 239.5) * z / 525.0, 1e-6);
    }
  }
  EXPECT_EQ(r->CountFinite(), finite);
  EXPECT_GT(finite, 640u * 480u / 2);
}

TEST(RgbdToCloudTest, JpegColourDecodes) {
  const auto depth_path = testing::DataPath("rgbd/open3d/SUN_depth.png");
  const auto color_path = testing::DataPath("rgbd/open3d/SUN_color.jpg");
  GRASPD_REQUIRE_DATA(depth_path);
  GRASPD_REQUIRE_DATA(color_path);
  const std::string depth_png = testing::ReadFileBytes(depth_path);
  const std::string color_jpg = testing::ReadFileBytes(color_path);
  const ImageView depth{0, 0, ImageEncoding::kPng, depth_png, 0.001};
  const ImageView color{0, 0, ImageEncoding::kJpeg, color_jpg};
  const Result<PointCloud> r = RgbdToCloud(depth, &color, {640, 480, 518.9, 519.5, 325.6, 253.7});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  const cv::Mat bgr = cv::imread(color_path.string(), cv::IMREAD_COLOR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(100, 200);
  EXPECT_EQ(r->colors[100 * 640 + 200], (Rgb{c[2], c[1], c[0]}));
}

std::string EncodePng(const cv::Mat& m) {
  std::vector<unsigned char> buf;
  EXPECT_TRUE(cv::imencode(".png", m, buf));
  return std::string(buf.begin(), buf.end());
}

TEST(RgbdToCloudTest, SizeAndDecodeErrorsNameTheirField) {
  const std::string depth_bytes = RawU16(std::vector<std::uint16_t>(12, 1000));
  const ImageView depth{4, 3, ImageEncoding::kDepthU16, depth_bytes};
  EXPECT_TRUE(RgbdToCloud(depth, nullptr, FourByThree()).ok());

  const std::string short_bytes = depth_bytes.substr(2);
  EXPECT_TRUE(IsInvalidArgument(
      RgbdToCloud({4, 3, ImageEncoding::kDepthU16, short_bytes}, nullptr, FourByThree()),
      "rgbd.depth.data"));
  EXPECT_TRUE(IsInvalidArgument(
      RgbdToCloud({3, 4, ImageEncoding::kDepthU16, depth_bytes}, nullptr, FourByThree()),
      "rgbd.depth.width_px"));
  PinholeIntrinsics bad = FourByThree();
  bad.fx_px = 0;
  EXPECT_TRUE(IsInvalidArgument(RgbdToCloud(depth, nullptr, bad), "rgbd.intrinsics.fx_px"));
  bad = FourByThree();
  bad.cy_px = NAN;
  EXPECT_TRUE(IsInvalidArgument(RgbdToCloud(depth, nullptr, bad), "rgbd.intrinsics.cy_px"));
  bad = FourByThree();
  bad.width_px = 100000;
  bad.height_px = 100000;
  EXPECT_TRUE(IsInvalidArgument(RgbdToCloud(depth, nullptr, bad), "rgbd.intrinsics.width_px"));
  ImageView no_scale = depth;
  no_scale.depth_scale_m = 0;
  EXPECT_TRUE(
      IsInvalidArgument(RgbdToCloud(no_scale, nullptr, FourByThree()), "rgbd.depth.depth_scale_m"));
  EXPECT_TRUE(IsInvalidArgument(
      RgbdToCloud({4, 3, ImageEncoding::kJpeg, depth_bytes}, nullptr, FourByThree()),
      "rgbd.depth.encoding"));

  const std::string rgb(4 * 3 * 3, '\0');
  const ImageView wrong_color{4, 2, ImageEncoding::kRgb8, rgb};
  EXPECT_TRUE(
      IsInvalidArgument(RgbdToCloud(depth, &wrong_color, FourByThree()), "rgbd.color.height_px"));
  const std::string small_png = EncodePng(cv::Mat(3, 2, CV_8UC3, cv::Scalar(1, 2, 3)));
  const ImageView small_color{0, 0, ImageEncoding::kPng, small_png};
  EXPECT_TRUE(IsInvalidArgument(RgbdToCloud(depth, &small_color, FourByThree(), "req"),
                                "req.color.width_px"));
  const ImageView depth_as_color{4, 3, ImageEncoding::kDepthU16, depth_bytes};
  EXPECT_TRUE(
      IsInvalidArgument(RgbdToCloud(depth, &depth_as_color, FourByThree()), "rgbd.color.encoding"));

  const std::string garbage = "this is not an image at all";
  EXPECT_TRUE(
      IsInvalidArgument(RgbdToCloud({0, 0, ImageEncoding::kPng, garbage}, nullptr, FourByThree()),
                        "rgbd.depth.data"));
  const std::string eight_bit = EncodePng(cv::Mat(3, 4, CV_8UC1, cv::Scalar(9)));
  const Result<PointCloud> not16 =
      RgbdToCloud({0, 0, ImageEncoding::kPng, eight_bit}, nullptr, FourByThree());
  ASSERT_TRUE(IsInvalidArgument(not16, "rgbd.depth.data"));
  EXPECT_NE(not16.error().message.find("16-bit"), std::string::npos);

  const std::string good_png = EncodePng(cv::Mat(3, 4, CV_16UC1, cv::Scalar(1000)));
  EXPECT_TRUE(RgbdToCloud({0, 0, ImageEncoding::kPng, good_png}, nullptr, FourByThree()).ok());
  for (const std::size_t keep :
       {std::size_t{8}, std::size_t{30}, good_png.size() / 2, good_png.size() - 13}) {
    const std::string cut = good_png.substr(0, keep);
    EXPECT_TRUE(IsInvalidArgument(
        RgbdToCloud({0, 0, ImageEncoding::kPng, cut}, nullptr, FourByThree()), "rgbd.depth.data"))
        << keep;
  }
  std::string corrupt_jpeg(2, '\xFF');
  corrupt_jpeg[1] = '\xD8';
  corrupt_jpeg += std::string(100, '\x42');
  const ImageView bad_jpeg{0, 0, ImageEncoding::kJpeg, corrupt_jpeg};
  EXPECT_TRUE(IsInvalidArgument(RgbdToCloud(depth, &bad_jpeg, FourByThree()), "rgbd.color.data"));
}

}  // namespace
}  // namespace graspd
