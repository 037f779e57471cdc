// DecodeGrayImage against OpenCV's own grey decode of the same real files,
// and every malformed input.
#include "core/markers/gray_image.h"

#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

void ExpectSameAsOpenCv(const std::string& relative) {
  const auto path = testing::DataPath(relative);
  GRASPD_REQUIRE_DATA(path);
  const Result<GrayImage> r = DecodeGrayImage(testing::ReadFileBytes(path), "frame");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  const cv::Mat expected = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(r->width_px, static_cast<std::uint32_t>(expected.cols));
  ASSERT_EQ(r->height_px, static_cast<std::uint32_t>(expected.rows));
  ASSERT_TRUE(expected.isContinuous());
  EXPECT_EQ(std::memcmp(r->pixels.data(), expected.data, r->pixels.size()), 0);
}

TEST(GrayImageTest, JpegMatchesOpenCvGreyDecode) {
  ExpectSameAsOpenCv("aruco/opencv_contrib/singlemarkersoriginal.jpg");
}

TEST(GrayImageTest, PngMatchesOpenCvGreyDecode) {
  ExpectSameAsOpenCv("aruco/opencv_contrib/gboriginal.png");
}

TEST(GrayImageTest, ColourPngBecomesLuminance) {
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(0, 0, 255));  // pure red
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", bgr, png));
  const Result<GrayImage> r =
      DecodeGrayImage(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()), "f");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->width_px, 3u);
  EXPECT_EQ(r->height_px, 2u);
  EXPECT_NEAR(r->pixels[0], 76, 1);  // 0.299 * 255
}

TEST(GrayImageTest, BadBytesAreInvalidArgumentNamingTheField) {
  const auto expect_bad = [](std::string_view bytes) {
    const Result<GrayImage> r = DecodeGrayImage(bytes, "frames[2].image");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(r.error().field, "frames[2].image");
  };
  expect_bad("");
  expect_bad("definitely not an image");
  cv::Mat img(4, 4, CV_8UC1, cv::Scalar(9));
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", img, png));
  std::string bytes(reinterpret_cast<const char*>(png.data()), png.size());
  expect_bad(std::string_view(bytes).substr(0, 20));  // header cut short
  std::string zero = bytes;
  std::memset(zero.data() + 16, 0, 8);  // IHDR width and height = 0
  expect_bad(zero);
  std::string huge = bytes;
  std::memset(huge.data() + 16, 0x7f, 8);  // IHDR claims 2^31 x 2^31
  expect_bad(huge);
  std::string truncated = bytes.substr(0, bytes.size() / 2);
  expect_bad(truncated);
}

}  // namespace
}  // namespace graspd
