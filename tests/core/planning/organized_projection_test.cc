#include "core/planning/organized_projection.h"

#include <gtest/gtest.h>

#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(OrganizedProjectionTest, RecoversTheIntrinsicsOfAHandMadeImage) {
  PointCloud c;
  c.width = 64;
  c.height = 48;
  for (std::uint32_t v = 0; v < c.height; ++v) {
    for (std::uint32_t u = 0; u < c.width; ++u) {
      const float z = 1.0f + 0.01f * static_cast<float>(u % 5);
      c.points.emplace_back((u - 31.5f) * z / 100.f, (v - 23.5f) * z / 110.f, z);
    }
  }
  auto cam = EstimateProjection(c);
  ASSERT_TRUE(cam.has_value());
  EXPECT_NEAR(cam->fx, 100.0, 1e-3);
  EXPECT_NEAR(cam->fy, 110.0, 1e-3);
  EXPECT_NEAR(cam->cx, 31.5, 1e-3);
  EXPECT_NEAR(cam->cy, 23.5, 1e-3);
}

TEST(OrganizedProjectionTest, UnorganizedOrNonPinholeCloudsGiveNothing) {
  EXPECT_FALSE(EstimateProjection(PointCloud::Unorganized({{0, 0, 1}})).has_value());
  PointCloud shuffled;
  shuffled.width = 20;
  shuffled.height = 20;
  for (int i = 0; i < 400; ++i) {
    shuffled.points.emplace_back(static_cast<float>((i * 7919) % 97) * 0.01f,
                                 static_cast<float>((i * 31) % 53) * 0.01f, 1.0f);
  }
  EXPECT_FALSE(EstimateProjection(shuffled).has_value());
}

TEST(OrganizedProjectionTest, GrabberFrameHasTheOpenNiIntrinsics) {
  const char* rel = "clouds/pcl/grabber_sequences/frame_20121214T142255.814212.pcd";
  GRASPD_REQUIRE_DATA(testing::DataPath(rel));
  auto cam = EstimateProjection(testing::LoadDataCloud(rel));
  ASSERT_TRUE(cam.has_value());
  EXPECT_NEAR(cam->fx, 525.0, 5.0);
  EXPECT_NEAR(cam->cx, 320.0, 5.0);
}

}  // namespace
}  // namespace graspd
