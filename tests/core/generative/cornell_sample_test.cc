#include "core/generative/cornell_sample.h"

#include <gtest/gtest.h>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(CornellSampleTest, ParsesCrlfAndSkipsNanRectangles) {
  const std::string text =
      "253 319.7 \r\n309 324 \r\n307 350 \r\n251 345.7\r\n"
      "NaN NaN\r\n1 2\r\n3 4\r\n5 6\r\n"
      "10 20\n30 20\n30 30\n10 30\n";
  auto rects = ParseCornellRectangles(text, "f");
  ASSERT_TRUE(rects.ok()) << rects.error().ToString();
  ASSERT_EQ(rects->size(), 2u);
  EXPECT_DOUBLE_EQ((*rects)[0].corners_px[0].x(), 253);
  EXPECT_DOUBLE_EQ((*rects)[0].corners_px[0].y(), 319.7);
  EXPECT_DOUBLE_EQ((*rects)[1].corners_px[2].y(), 30);
}

TEST(CornellSampleTest, RejectsMalformedText) {
  EXPECT_FALSE(ParseCornellRectangles("1 2\n3 4\n5 6\n", "f").ok());
  auto bad = ParseCornellRectangles("1 x\n3 4\n5 6\n7 8\n", "cpos");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(bad.error().field, "cpos");
}

TEST(CornellSampleTest, LoadsARealSample) {
  const auto dir = testing::DataPath("cornell");
  GRASPD_REQUIRE_DATA(dir / "pcd0100cpos.txt");
  auto ids = ListCornellSamples(dir.string());
  ASSERT_TRUE(ids.ok());
  EXPECT_EQ(ids->size(), 50u);
  EXPECT_EQ(ids->front(), "pcd0100");
  auto s = LoadCornellSample(dir.string(), "pcd0100");
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  EXPECT_EQ(s->images.depth.width_px, 640u);
  EXPECT_EQ(s->images.depth.height_px, 480u);
  ASSERT_TRUE(s->images.color);
  EXPECT_EQ(s->images.color->rgb.size(), 640u * 480u * 3u);
  EXPECT_FALSE(s->positives.empty());
  const float z = s->images.depth.at(320, 240);
  EXPECT_GT(z, 0.3f);
  EXPECT_LT(z, 3.0f);
  const Eigen::Vector2d c = MeanOfVertices(s->positives);
  EXPECT_GT(c.x(), 200);
  EXPECT_LT(c.x(), 400);
}

TEST(CornellSampleTest, MissingFilesAreErrors) {
  EXPECT_EQ(ListCornellSamples("/nonexistent").error().code, ErrorCode::kNotFound);
  auto s = LoadCornellSample("/nonexistent", "pcd0100");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace graspd
