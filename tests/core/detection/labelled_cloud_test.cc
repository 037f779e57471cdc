// CutLabelledCloud on a hand-built 4x3 organized cloud: which points a box
// keeps, NaN skipping, colours, normals and pixel indices; box and cloud errors.
#include "core/detection/labelled_cloud.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace graspd {
namespace {

constexpr std::uint32_t kWidth = 4, kHeight = 3;

// Point at pixel (u, v) = (u, v, 1) metres, colour (10u, 10v, 7); pixel (2, 1)
// has no return.
PointCloud Organized() {
  PointCloud c;
  c.width = kWidth;
  c.height = kHeight;
  c.frame_id = "camera";
  for (std::uint32_t v = 0; v < kHeight; ++v) {
    for (std::uint32_t u = 0; u < kWidth; ++u) {
      c.points.emplace_back(static_cast<float>(u), static_cast<float>(v), 1.0f);
      c.colors.push_back(
          Rgb{static_cast<std::uint8_t>(10 * u), static_cast<std::uint8_t>(10 * v), 7});
    }
  }
  c.points[1 * kWidth + 2].x() = std::numeric_limits<float>::quiet_NaN();
  return c;
}

Detection Box(int x, int y, int w, int h) {
  Detection d;
  d.class_id = 39;
  d.label = "bottle";
  d.confidence = 0.8f;
  d.box = ImageBox{x, y, w, h};
  return d;
}

TEST(LabelledCloudTest, KeepsTheFinitePointsOfTheBoxWithColoursAndIndices) {
  const auto cut = CutLabelledCloud(Organized(), Box(1, 0, 2, 2), 3);
  ASSERT_TRUE(cut.ok()) << cut.error().ToString();
  EXPECT_EQ(cut->id, 3u);
  EXPECT_EQ(cut->detection.label, "bottle");
  EXPECT_EQ(cut->cloud.frame_id, "camera");
  EXPECT_FALSE(cut->cloud.organized());
  EXPECT_TRUE(cut->cloud.IsConsistent());
  // Pixels (1,0) (2,0) (1,1); (2,1) is NaN.
  ASSERT_EQ(cut->cloud.size(), 3u);
  EXPECT_EQ(cut->cloud.width, 3u);
  EXPECT_EQ(cut->pixel_indices, (std::vector<std::uint32_t>{1, 2, 5}));
  for (std::size_t i = 0; i < cut->cloud.size(); ++i) {
    const std::uint32_t u = cut->pixel_indices[i] % kWidth, v = cut->pixel_indices[i] / kWidth;
    EXPECT_EQ(cut->cloud.points[i],
              Eigen::Vector3f(static_cast<float>(u), static_cast<float>(v), 1.0f));
    EXPECT_EQ(cut->cloud.colors[i],
              (Rgb{static_cast<std::uint8_t>(10 * u), static_cast<std::uint8_t>(10 * v), 7}));
  }
  EXPECT_FALSE(cut->cloud.has_normals());
}

TEST(LabelledCloudTest, WholeImageBoxAndNormalsAndNoColours) {
  PointCloud c = Organized();
  c.colors.clear();
  c.normals.assign(c.size(), Eigen::Vector3f::UnitZ());
  const auto cut = CutLabelledCloud(c, Box(0, 0, kWidth, kHeight), 1);
  ASSERT_TRUE(cut.ok()) << cut.error().ToString();
  EXPECT_EQ(cut->cloud.size(), kWidth * kHeight - 1);
  EXPECT_FALSE(cut->cloud.has_colors());
  EXPECT_EQ(cut->cloud.normals.size(), cut->cloud.size());
  EXPECT_TRUE(cut->cloud.IsConsistent());
}

TEST(LabelledCloudTest, ABoxOfOnlyHolesGivesAnEmptyCloud) {
  const auto cut = CutLabelledCloud(Organized(), Box(2, 1, 1, 1), 1);
  ASSERT_TRUE(cut.ok());
  EXPECT_TRUE(cut->cloud.empty());
  EXPECT_TRUE(cut->pixel_indices.empty());
  EXPECT_TRUE(cut->cloud.IsConsistent());
}

void ExpectBoxError(const ImageBox& box, const std::string& fragment) {
  Detection d = Box(0, 0, 1, 1);
  d.box = box;
  const auto cut = CutLabelledCloud(Organized(), d, 1, "request.target.box");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(cut.error().field, "request.target.box");
  EXPECT_NE(cut.error().message.find(fragment), std::string::npos) << cut.error().message;
}

TEST(LabelledCloudTest, BoxesOutsideTheImageOrEmptyAreInvalidArgument) {
  ExpectBoxError({3, 0, 2, 1}, "box 3,0 2x1 exceeds 4x3");
  ExpectBoxError({0, 2, 1, 2}, "exceeds 4x3");
  ExpectBoxError({-1, 0, 2, 2}, "exceeds");
  ExpectBoxError({0, 0, 0, 2}, "empty");
  ExpectBoxError({0, 0, 2, -1}, "empty");
  ExpectBoxError({2147483000, 0, 2000, 1}, "exceeds");  // no int overflow
}

TEST(LabelledCloudTest, UnorganizedOrInconsistentCloudsAreInvalidArgument) {
  const PointCloud flat =
      PointCloud::Unorganized({Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones()});
  const auto a = CutLabelledCloud(flat, Box(0, 0, 1, 1), 1);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(a.error().field, "target");
  EXPECT_NE(a.error().message.find("organized"), std::string::npos);

  PointCloud broken = Organized();
  broken.points.pop_back();
  EXPECT_FALSE(CutLabelledCloud(broken, Box(0, 0, 1, 1), 1).ok());
}

}  // namespace
}  // namespace graspd
